#pragma once

#include <algorithm>

#include "a3/bilateral_constraint.h"

namespace a3 {

struct ConstraintType;

/// A rod of a scene file's "constraints" list: from `particle` to the particle `other`, or
/// (other < 0) to the fixed `point`; `length` 0 takes the distance at the start.
struct RodParams {
  int particle = 0;
  int other = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double length = 0.0;
};

/// A rigid rod of length L between particles i and j, or between particle i and a fixed point
/// p (then x_j is p and v_j = 0). With d = x_i - x_j, in Witkin's quadratic form (a length to
/// first order: C ≈ |d| - L, and smooth even at d = 0):
///   C = (d·d - L²) / (2L),  ∂C/∂x_i = d/L = -∂C/∂x_j,  J̇ q̇ = |v_i - v_j|² / L.
class RodConstraint final : public BilateralConstraint {
 public:
  /// Throws std::invalid_argument unless 0 <= i != j and L is positive and finite.
  RodConstraint(int i, int j, double length);
  /// A rod from particle i to the fixed point p.
  RodConstraint(int i, const Eigen::Vector3d& point, double length);

  std::string_view name() const override { return "rod"; }
  int rows() const override { return 1; }
  int lastParticle() const override { return std::max(i_, j_); }
  void evaluate(ConstPoints x, ConstPoints v, ConstraintRow* out) const override;
  double scale() const override { return length_; }
  std::string describe() const override;
  /// A segment between two particles; a guide line to a fixed point.
  void draw(ConstPoints x, Geometry& out) const override;

  int first() const { return i_; }
  /// The other particle, or -1 for a rod to a fixed point.
  int second() const { return fixed_ ? -1 : j_; }
  const Eigen::Vector3d& point() const { return point_; }
  double length() const { return length_; }

 private:
  int i_, j_;
  bool fixed_;
  Eigen::Vector3d point_;
  double length_;
};

/// How a scene file lists it (a3/constraint_type.h).
const ConstraintType& rodConstraintType();

}  // namespace a3
