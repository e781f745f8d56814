#include "constraints/line_constraint.h"

#include <any>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "a3/mechanical_system.h"
#include "constraints/constraint_type.h"
#include "linalg/unit_vector.h"

namespace a3 {

LineConstraint::LineConstraint(int i, const Eigen::Vector3d& point,
                               const Eigen::Vector3d& direction, double drawn)
    : i_(i), point_(point), direction_(direction), drawn_(drawn) {
  if (i < 0) throw std::invalid_argument("a line constraint's particle index is negative");
  if (!point.allFinite()) throw std::invalid_argument("a line's point must be finite");
  if (!hasDirection(direction))
    throw std::invalid_argument("a line's direction must be a finite nonzero vector");
  if (!(drawn > 0.0) || !std::isfinite(drawn))
    throw std::invalid_argument("a line constraint's drawn length must be positive and finite");
  direction_ = unitVector(direction);
  // e₁ = u × (the axis least parallel to u), normalized; e₂ = u × e₁.
  Eigen::Index axis = 0;
  direction_.cwiseAbs().minCoeff(&axis);
  e1_ = direction_.cross(Eigen::Vector3d::Unit(axis)).normalized();
  e2_ = direction_.cross(e1_);
}

void LineConstraint::evaluate(ConstPoints x, ConstPoints, ConstraintRow* out) const {
  const Eigen::Vector3d d = x.col(i_) - point_;
  // C_k = e_k·(x - p), ∂C_k/∂x = e_k, J̇_k q̇ = 0
  out[0].setLinear(i_, e1_, d);
  out[1].setLinear(i_, e2_, d);
}

std::string LineConstraint::describe() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "line of particle %d through (%g, %g, %g), along (%g, %g, %g)", i_,
                point_.x(), point_.y(), point_.z(), direction_.x(), direction_.y(), direction_.z());
  return buf;
}

void LineConstraint::draw(ConstPoints, Geometry& out) const {
  out.guides.push_back(point_ - drawn_ * direction_);
  out.guides.push_back(point_ + drawn_ * direction_);
}

const ConstraintType& lineConstraintType() {
  static const ConstraintType type{
      "line",
      "a particle on a straight wire",
      typeid(LineParams),
      [] { return std::any(LineParams{}); },
      [](SceneFields& f, std::any& a, long particles) {
        auto& p = paramsOf<LineParams>(a);
        f.integer("particle", p.particle, 0, static_cast<int>(particles - 1));
        f.point("point", p.point);
        f.direction("direction", p.direction, "a non-zero direction");
        f.length("halfLength", p.halfLength);
      },
      [](MechanicalSystem& s, const std::any& a) {
        const auto& p = paramsOf<LineParams>(a);
        s.addRigidConstraint(
            std::make_unique<LineConstraint>(p.particle, p.point, p.direction, p.halfLength));
      },
  };
  return type;
}

}  // namespace a3
