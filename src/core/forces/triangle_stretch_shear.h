#pragma once
// Baraff and Witkin's (1998, section 4.2) stretch and shear energies on a cloth's triangles,
// over the cloth's rest (u, v) parametrization.

#include <Eigen/Core>
#include <vector>

#include "a3/effect.h"

namespace a3 {

/// How ∂F/∂x treats the parts of the energy's Hessian that can make -∂F/∂x indefinite.
enum class TriangleJacobian {
  kDefinite,  ///< those parts dropped: -∂F/∂x positive semidefinite (for implicit Euler)
  kExact,     ///< the whole Hessian (for tests against central differences)
};

/// For a triangle with rest coordinates (u_k, v_k) and positions x_k (k = 0, 1, 2), the map
/// from the rest plane to space has columns w_u = ∂x/∂u and w_v = ∂x/∂v:
///   [w_u w_v] = [x_1 - x_0, x_2 - x_0] [[u_1 - u_0, u_2 - u_0], [v_1 - v_0, v_2 - v_0]]⁻¹,
/// constant over the triangle. With a the triangle's rest area, the conditions are
///   stretch C_u = a (|w_u| - 1), C_v = a (|w_v| - 1),   shear C_s = a w_u·w_v,
/// and each has energy E = ½ (k / a) C² (the triangle's strain energy: ½ k a ε² with
/// ε = |w_u| - 1, …), so that k is the sheet's stiffness per unit area (N/m, energy per unit
/// area per unit strain squared) and a finer grid of the same sheet stores the same energy.
/// Each condition's force is F = -(k / a) C ∂C/∂x - k_d (∂C/∂x) Ċ, k_d = damping × k / a.
///
/// Serial (it does not split by particle): its forces are the same bits on any thread count.
/// It keeps no state of an evaluation, so evaluations may run at once; nothing allocates
/// after construction.
class TriangleStretchShear final : public Effect {
 public:
  /// Triangles over particles whose rest coordinates are uv.col(p) (lengths); stretch and
  /// shear stiffness per unit area (>= 0), damping a time (>= 0, seconds). Throws
  /// std::invalid_argument naming the bad value (a negative stiffness, a degenerate
  /// triangle, a particle uv lacks).
  TriangleStretchShear(const std::vector<Eigen::Vector3i>& triangles, const Eigen::Matrix2Xd& uv,
                       double stretch, double shear, double damping,
                       TriangleJacobian jacobian = TriangleJacobian::kDefinite);

  std::string_view name() const override { return "triangleStretchShear"; }
  void addForces(ConstPoints x, ConstPoints v, double t, Points f) const override;
  /// U = Σ ½ (k / a) (C_u² + C_v²) + ½ (k_s / a) C_s²
  double potentialEnergy(ConstPoints x, double t) const override;
  /// See triangle_stretch_shear.cpp for the blocks and what kDefinite drops.
  void addJacobians(ConstPoints x, ConstPoints v, double t, ForceJacobian& J) const override;
  /// Each triangle's frame once, for its force and its Jacobian.
  void addForcesAndJacobians(ConstPoints x, ConstPoints v, double t, Points f,
                             ForceJacobian& J) const override;
  /// A triangle stretched beyond kTornStretch along u or v (a3/divergence.h).
  std::optional<std::string> findDivergence(ConstPoints x) const override;

  int size() const { return static_cast<int>(tri_.size()); }
  /// Rest area a of triangle k.
  double restArea(int k) const { return tri_[k].area; }
  /// (|w_u| - 1, |w_v| - 1, w_u·w_v) of triangle k at x: the strains along u and v and the
  /// shear (C / a).
  Eigen::Vector3d strains(ConstPoints x, int k) const;

 private:
  struct Triangle {
    int p[3];
    double du[3], dv[3];  ///< ∂w_u/∂x_k = du[k] I, ∂w_v/∂x_k = dv[k] I
    double area;
  };
  std::vector<Triangle> tri_;
  double kStretch_, kShear_, damping_;
  TriangleJacobian jacobian_;

  struct Frame;  // w_u, w_v of a triangle, their lengths and directions (the .cpp)
  static Frame frameOf(const Triangle& T, ConstPoints x);
  void recordPattern(ForceJacobian& J) const;
  void addTriangleForce(const Triangle& T, const Frame& F, ConstPoints v, Points f) const;
  void addTriangleJacobian(const Triangle& T, const Frame& F, ForceJacobian& J) const;
};

}  // namespace a3
