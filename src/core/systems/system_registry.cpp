#include "a3/system_type.h"
#include "systems/chain_system.h"
#include "systems/cloth_system.h"
#include "systems/constrained_systems.h"
#include "systems/jelly_system.h"
#include "systems/pendulum_system.h"
#include "systems/simple_system.h"

namespace a3 {

const std::vector<const SystemType*>& systemTypes() {
  static const std::vector<const SystemType*> table = {
      &simpleSystemType(),      &pendulumSystemType(),       &chainSystemType(),
      &clothSystemType(),       &jellySystemType(),          &beadSystemType(),
      &rodPendulumSystemType(), &doublePendulumSystemType(), &rodChainSystemType(),
  };
  return table;
}

const SystemType* findSystemType(std::string_view name) {
  for (const SystemType* t : systemTypes())
    if (t->name == name) return t;
  return nullptr;
}

const SystemType& systemTypeOf(const std::type_info& params) {
  for (const SystemType* t : systemTypes())
    if (t->params == params) return *t;
  throw std::logic_error(std::string("no system type has parameters of type ") + params.name());
}

std::string systemTypeNames() {
  std::string out;
  const auto& all = systemTypes();
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (k > 0) out += k + 1 == all.size() ? " or " : ", ";
    out += all[k]->name;
  }
  return out;
}

}  // namespace a3
