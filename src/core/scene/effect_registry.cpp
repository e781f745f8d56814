// The lookups over both registries of a scene file's "effects" entries.

#include <stdexcept>

#include "scene/effect_type.h"

namespace a3 {

const std::vector<const EffectType*>& effectTypes() {
  static const std::vector<const EffectType*> table = [] {
    std::vector<const EffectType*> all = forceTypes();
    all.insert(all.end(), projectionTypes().begin(), projectionTypes().end());
    return all;
  }();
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
