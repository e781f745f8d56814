#include <stdexcept>

#include "forces/effect_type.h"
#include "forces/wind.h"
#include "projections/floor_collider.h"
#include "projections/self_collision.h"
#include "projections/sphere_collider.h"

namespace a3 {

const std::vector<const EffectType*>& effectTypes() {
  static const std::vector<const EffectType*> table = {
      &windEffectType(),
      &sphereEffectType(),
      &floorEffectType(),
      &selfCollisionEffectType(),
  };
  return table;
}

const EffectType* findEffectType(std::string_view name) {
  for (const EffectType* t : effectTypes())
    if (t->name == name) return t;
  return nullptr;
}

const EffectType& effectTypeOf(const std::type_info& params) {
  for (const EffectType* t : effectTypes())
    if (t->params == params) return *t;
  throw std::logic_error(std::string("no effect type has parameters of type ") + params.name());
}

}  // namespace a3
