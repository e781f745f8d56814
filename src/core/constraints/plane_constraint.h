#pragma once

#include "a3/bilateral_constraint.h"

namespace a3 {

struct ConstraintType;

/// A plane of a scene file's "constraints" list, holding `particle`.
struct PlaneParams {
  int particle = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
};

/// Particle i on the plane through p of unit normal n (sliding on it both ways):
///   C = n·(x_i - p),  ∂C/∂x_i = n,  J̇ q̇ = 0.
class PlaneConstraint final : public BilateralConstraint {
 public:
  /// Throws std::invalid_argument unless i >= 0, p finite, n finite and nonzero (normalized
  /// here) and scale positive: the length its violation is judged against.
  PlaneConstraint(int i, const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                  double scale = 1.0);

  std::string_view name() const override { return "plane"; }
  int rows() const override { return 1; }
  int lastParticle() const override { return i_; }
  void evaluate(ConstPoints x, ConstPoints v, ConstraintRow* out) const override;
  double scale() const override { return scale_; }
  std::string describe() const override;

  const Eigen::Vector3d& normal() const { return normal_; }

 private:
  int i_;
  Eigen::Vector3d point_, normal_;
  double scale_;
};

/// How a scene file lists it (a3/constraint_type.h).
const ConstraintType& planeConstraintType();

}  // namespace a3
