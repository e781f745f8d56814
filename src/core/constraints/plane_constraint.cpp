#include "constraints/plane_constraint.h"

#include <any>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "a3/mechanical_system.h"
#include "constraints/constraint_type.h"
#include "linalg/unit_vector.h"

namespace a3 {

PlaneConstraint::PlaneConstraint(int i, const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                 double scale)
    : i_(i), point_(point), normal_(normal), scale_(scale) {
  if (i < 0) throw std::invalid_argument("a plane constraint's particle index is negative");
  if (!point.allFinite()) throw std::invalid_argument("a plane's point must be finite");
  if (!hasDirection(normal))
    throw std::invalid_argument("a plane's normal must be a finite nonzero vector");
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw std::invalid_argument("a plane constraint's scale must be positive and finite");
  normal_ = unitVector(normal);
}

void PlaneConstraint::evaluate(ConstPoints x, ConstPoints, ConstraintRow* out) const {
  // C = n·(x - p), ∂C/∂x = n, J̇ q̇ = 0
  out->setLinear(i_, normal_, x.col(i_) - point_);
}

std::string PlaneConstraint::describe() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "plane of particle %d through (%g, %g, %g), normal (%g, %g, %g)",
                i_, point_.x(), point_.y(), point_.z(), normal_.x(), normal_.y(), normal_.z());
  return buf;
}

const ConstraintType& planeConstraintType() {
  static const ConstraintType type{
      "plane",
      "a particle sliding on a plane",
      typeid(PlaneParams),
      [] { return std::any(PlaneParams{}); },
      [](SceneFields& f, std::any& a, long particles) {
        auto& p = paramsOf<PlaneParams>(a);
        f.integer("particle", p.particle, 0, static_cast<int>(particles - 1));
        f.point("point", p.point);
        f.direction("normal", p.normal, "a non-zero normal");
      },
      [](MechanicalSystem& s, const std::any& a) {
        const auto& p = paramsOf<PlaneParams>(a);
        s.addRigidConstraint(std::make_unique<PlaneConstraint>(p.particle, p.point, p.normal));
      },
  };
  return type;
}

}  // namespace a3
