#include "constraints/circle_constraint.h"

#include <any>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "a3/mechanical_system.h"
#include "constraints/constraint_type.h"
#include "linalg/unit_vector.h"

namespace a3 {

CircleConstraint::CircleConstraint(int i, const Eigen::Vector3d& centre, double radius,
                                   const Eigen::Vector3d& normal)
    : i_(i), centre_(centre), radius_(radius), normal_(normal) {
  if (i < 0) throw std::invalid_argument("a circle constraint's particle index is negative");
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("a circle's radius must be positive and finite");
  if (!centre.allFinite()) throw std::invalid_argument("a circle's centre must be finite");
  if (!hasDirection(normal))
    throw std::invalid_argument("a circle's normal must be a finite nonzero vector");
  normal_ = unitVector(normal);
}

void CircleConstraint::evaluate(ConstPoints x, ConstPoints v, ConstraintRow* out) const {
  const Eigen::Vector3d d = x.col(i_) - centre_;
  const double R = radius_;
  // On the sphere: C₁ = (d·d - R²)/(2R), ∂C₁/∂x = d/R, J̇₁ q̇ = v·v / R
  ConstraintRow& sphere = out[0];
  sphere.i = sphere.j = i_;
  sphere.c = (d.squaredNorm() - R * R) / (2 * R);
  sphere.gi = d / R;
  sphere.gj.setZero();
  sphere.jdotv = v.col(i_).squaredNorm() / R;
  // In the plane: C₂ = n·d, ∂C₂/∂x = n, J̇₂ q̇ = 0
  out[1].setLinear(i_, normal_, d);
}

std::string CircleConstraint::describe() const {
  char buf[200];
  std::snprintf(
      buf, sizeof buf, "circle of particle %d, centre (%g, %g, %g), radius %g, normal (%g, %g, %g)",
      i_, centre_.x(), centre_.y(), centre_.z(), radius_, normal_.x(), normal_.y(), normal_.z());
  return buf;
}

Eigen::Vector3d CircleConstraint::pointAt(const Eigen::Vector3d& from, double angle) const {
  return centre_ + radius_ * (std::cos(angle) * from + std::sin(angle) * normal_.cross(from));
}

void CircleConstraint::draw(ConstPoints, Geometry& out) const {
  // Any unit vector in the plane: n × (the axis least parallel to n), normalized.
  Eigen::Index axis = 0;
  normal_.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d from = normal_.cross(Eigen::Vector3d::Unit(axis)).normalized();
  constexpr double kTwoPi = 6.283185307179586476925;
  for (int k = 0; k < kWireSegments; ++k) {
    out.guides.push_back(pointAt(from, kTwoPi * k / kWireSegments));
    out.guides.push_back(pointAt(from, kTwoPi * (k + 1) / kWireSegments));
  }
}

const ConstraintType& circleConstraintType() {
  static const ConstraintType type{
      "circle",
      "a particle on a circular wire (Witkin's bead)",
      typeid(CircleParams),
      [] { return std::any(CircleParams{}); },
      [](SceneFields& f, std::any& a, long particles) {
        auto& p = paramsOf<CircleParams>(a);
        f.integer("particle", p.particle, 0, static_cast<int>(particles - 1));
        f.point("centre", p.centre);
        f.length("radius", p.radius);
        f.direction("normal", p.normal, "a non-zero normal");
      },
      [](MechanicalSystem& s, const std::any& a) {
        const auto& p = paramsOf<CircleParams>(a);
        s.addRigidConstraint(
            std::make_unique<CircleConstraint>(p.particle, p.centre, p.radius, p.normal));
      },
  };
  return type;
}

}  // namespace a3
