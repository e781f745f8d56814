#pragma once

#include "a3/bilateral_constraint.h"

namespace a3 {

struct ConstraintType;

/// A circular wire of a scene file's "constraints" list, holding `particle`.
struct CircleParams {
  int particle = 0;
  Eigen::Vector3d centre = Eigen::Vector3d(0, 1, 0);
  double radius = 1.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// Witkin's bead on a wire: particle i on the circle of centre c and radius R in the plane of
/// unit normal n, as two scalar constraints, on the sphere and in the plane. With d = x_i - c:
///   C₁ = (d·d - R²) / (2R),  ∂C₁/∂x_i = d/R,  J̇₁ q̇ = v_i·v_i / R;
///   C₂ = n·d,                ∂C₂/∂x_i = n,    J̇₂ q̇ = 0.
/// C₁ is a length to first order (C₁ ≈ |d| - R) and smooth at the centre.
class CircleConstraint final : public BilateralConstraint {
 public:
  /// Throws std::invalid_argument unless i >= 0, R is positive and finite, c finite and n a
  /// finite nonzero vector (normalized here).
  CircleConstraint(int i, const Eigen::Vector3d& centre, double radius,
                   const Eigen::Vector3d& normal);

  std::string_view name() const override { return "circle"; }
  int rows() const override { return 2; }
  int lastParticle() const override { return i_; }
  void evaluate(ConstPoints x, ConstPoints v, ConstraintRow* out) const override;
  double scale() const override { return radius_; }
  std::string describe() const override;
  /// The wire, as a closed polyline of guide lines.
  void draw(ConstPoints x, Geometry& out) const override;

  int particle() const { return i_; }
  const Eigen::Vector3d& centre() const { return centre_; }
  double radius() const { return radius_; }
  const Eigen::Vector3d& normal() const { return normal_; }
  /// The point of the wire at angle θ from `from` (a unit vector in its plane), turning towards
  /// n × from: c + R (cos θ from + sin θ n × from).
  Eigen::Vector3d pointAt(const Eigen::Vector3d& from, double angle) const;

  /// Segments of the drawn wire.
  static constexpr int kWireSegments = 96;

 private:
  int i_;
  Eigen::Vector3d centre_;
  double radius_;
  Eigen::Vector3d normal_;
};

/// How a scene file lists it (a3/constraint_type.h).
const ConstraintType& circleConstraintType();

}  // namespace a3
