#include "a3/floor_collider.h"

#include <algorithm>

#include "a3/effect_type.h"
#include "a3/mechanical_system.h"

namespace a3 {

void FloorCollider::project(Points x, Points v, ConstPoints, double, double) const {
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    if (x(1, i) > height_) continue;  // on the floor counts: its downward velocity goes
    x(1, i) = height_;
    v(1, i) = std::max(v(1, i), 0.0);
  }
}

double FloorCollider::violation(ConstPoints x) const {
  return x.cols() ? std::max(0.0, height_ - x.row(1).minCoeff()) : 0.0;
}

const EffectType& floorEffectType() {
  static const EffectType type{
      "floor",
      typeid(FloorParams),
      [] { return std::any(FloorParams{}); },
      [](SceneFields& f, std::any& a) { f.number("height", paramsOf<FloorParams>(a).height); },
      [](MechanicalSystem& s, const std::any& a) {
        s.addConstraint(std::make_unique<FloorCollider>(paramsOf<FloorParams>(a).height));
      },
  };
  return type;
}

}  // namespace a3
