#pragma once

#include "a3/bilateral_constraint.h"

namespace a3 {

struct ConstraintType;

/// A straight wire of a scene file's "constraints" list, holding `particle`; `halfLength` is
/// how far it is drawn either side of `point`.
struct LineParams {
  int particle = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  double halfLength = 1.0;
};

/// Particle i on the straight line through p along the unit direction u (a bead on a straight
/// wire), as two planes containing the line, of unit normals e₁, e₂ ⟂ u and each other:
///   C_k = e_k·(x_i - p),  ∂C_k/∂x_i = e_k,  J̇_k q̇ = 0   (k = 1, 2).
class LineConstraint final : public BilateralConstraint {
 public:
  /// Throws std::invalid_argument unless i >= 0, p finite, u finite and nonzero (normalized
  /// here) and `drawn` (the half-length of the drawn wire, and the length its violation is
  /// judged against) positive.
  LineConstraint(int i, const Eigen::Vector3d& point, const Eigen::Vector3d& direction,
                 double drawn = 1.0);

  std::string_view name() const override { return "line"; }
  int rows() const override { return 2; }
  int lastParticle() const override { return i_; }
  void evaluate(ConstPoints x, ConstPoints v, ConstraintRow* out) const override;
  double scale() const override { return drawn_; }
  std::string describe() const override;
  /// The wire from p - drawn u to p + drawn u, as a guide line.
  void draw(ConstPoints x, Geometry& out) const override;

  const Eigen::Vector3d& direction() const { return direction_; }

 private:
  int i_;
  Eigen::Vector3d point_, direction_, e1_, e2_;
  double drawn_;
};

/// How a scene file lists it (a3/constraint_type.h).
const ConstraintType& lineConstraintType();

}  // namespace a3
