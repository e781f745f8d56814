// The forces a scene file's "effects" can add (scene/effect_type.h): one line each.

#include "forces/wind.h"
#include "scene/effect_type.h"

namespace a3 {

const std::vector<const EffectType*>& forceTypes() {
  static const std::vector<const EffectType*> table = {
      &windEffectType(),
  };
  return table;
}

}  // namespace a3
