#include "projections/floor_collider.h"

#include <algorithm>

#include "a3/mechanical_system.h"
#include "projections/coulomb_friction.h"
#include "scene/effect_type.h"

namespace a3 {

void FloorCollider::project(Points x, Points v, ConstPoints start, double, double) const {
  const bool started = start.cols() == x.cols();
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    if (x(1, i) > height_) continue;  // on the floor counts: its downward velocity goes
    x(1, i) = height_;
    const double dvn = std::max(-v(1, i), 0.0);
    v(1, i) = std::max(v(1, i), 0.0);
    if (friction_ == 0) continue;
    Eigen::Vector3d vi = v.col(i);
    const bool stuck = applyCoulombFriction(vi, Eigen::Vector3d::UnitY(), friction_, dvn);
    v.col(i) = vi;
    // Static friction held it for the whole step: no horizontal motion, (x, z) ← (x, z) at the
    // start, so that a particle at rest stays at rest whatever the stepper moved it by. (A
    // sliding one keeps the step's position: an error of μ Δv_n h / 2 a step, first order.)
    if (stuck && started) {
      x(0, i) = start(0, i);
      x(2, i) = start(2, i);
    }
  }
}

double FloorCollider::violation(ConstPoints x) const {
  return x.cols() ? std::max(0.0, height_ - x.row(1).minCoeff()) : 0.0;
}

void FloorCollider::describeContacts(ConstPoints x, std::vector<Contact>& out) const {
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    if (x(1, i) <= height_ + kContactSlack) out.push_back({x.col(i), Eigen::Vector3d::UnitY()});
}

const EffectType& floorEffectType() {
  static const EffectType type{
      "floor",
      typeid(FloorParams),
      [] { return std::any(FloorParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& p = paramsOf<FloorParams>(a);
        f.number("height", p.height);
        f.nonNegative("friction", p.friction);
      },
      [](MechanicalSystem& s, const std::any& a) {
        const auto& p = paramsOf<FloorParams>(a);
        s.addProjection(std::make_unique<FloorCollider>(p.height, p.friction));
      },
  };
  return type;
}

}  // namespace a3
