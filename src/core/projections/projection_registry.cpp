// The after-step projections a scene file's "effects" can add (scene/effect_type.h), the
// colliders: one line each.

#include "projections/floor_collider.h"
#include "projections/self_collision.h"
#include "projections/sphere_collider.h"
#include "scene/effect_type.h"

namespace a3 {

const std::vector<const EffectType*>& projectionTypes() {
  static const std::vector<const EffectType*> table = {
      &sphereEffectType(),
      &floorEffectType(),
      &selfCollisionEffectType(),
  };
  return table;
}

}  // namespace a3
