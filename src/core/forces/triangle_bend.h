#pragma once
// Baraff and Witkin's (1998, section 4.3) bend energy across the interior edges of a
// triangle mesh: the condition C = θ - θ_0, θ the dihedral angle of the two triangles.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "a3/effect.h"

namespace a3 {

/// A hinge: two triangles (x_1, x_3, x_4) and (x_2, x_4, x_3) sharing the edge e = x_4 - x_3.
/// Its angle θ = atan2((n_1 × n_2)·e/|e|, n_1·n_2) with n_1 = (x_1 - x_3) × (x_1 - x_4),
/// n_2 = (x_2 - x_4) × (x_2 - x_3) (the triangles' normals), in (-π, π], 0 when flat. Its
/// energy is E = ½ k_e (θ - θ_0)² with θ_0 the rest angle and
///   k_e = stiffness × 3 |e|² / (A_1 + A_2)
/// at rest (the discrete shells' weight, Grinspun et al. 2003): with stiffness the sheet's
/// bending stiffness (N m, energy per unit area per unit curvature squared up to a constant of
/// the mesh's pattern), a finer grid of the same sheet bent to the same shape stores the same
/// energy. Damping: F = -k_d (∂θ/∂x) θ̇, k_d = damping × k_e.
///
/// Serial (it does not split by particle): the same bits on any thread count. It keeps no
/// state of an evaluation, so evaluations may run at once; nothing allocates after
/// construction.
class TriangleBend final : public Effect {
 public:
  /// The hinges of every edge two of `triangles` share (consistently oriented: one lists the
  /// edge as p → q, the other as q → p), their rest angles and weights from `rest` (one column
  /// per particle). stiffness >= 0, damping >= 0 (seconds). Throws std::invalid_argument
  /// naming the bad value (a negative stiffness, a particle `rest` lacks, an edge of three
  /// triangles, triangles oriented against each other, a triangle without area).
  TriangleBend(const std::vector<Eigen::Vector3i>& triangles, const Eigen::Matrix3Xd& rest,
               double stiffness, double damping);

  std::string_view name() const override { return "triangleBend"; }
  void addForces(ConstPoints x, ConstPoints v, double t, Points f) const override;
  /// U = Σ ½ k_e (θ - θ_0)²
  double potentialEnergy(ConstPoints x, double t) const override;
  /// -k_e ∇θ ∇θᵀ (Gauss-Newton; see triangle_bend.cpp) and -k_d ∇θ ∇θᵀ.
  void addJacobians(ConstPoints x, ConstPoints v, double t, ForceJacobian& J) const override;
  /// Each hinge's angle once, for its force and its Jacobian.
  void addForcesAndJacobians(ConstPoints x, ConstPoints v, double t, Points f,
                             ForceJacobian& J) const override;

  int size() const { return static_cast<int>(hinge_.size()); }
  /// The particles (x_1, x_2, x_3, x_4) of hinge k.
  std::array<int, 4> particles(int k) const;
  /// k_e of hinge k.
  double stiffness(int k) const { return hinge_[k].k; }
  double restAngle(int k) const { return hinge_[k].rest; }
  /// θ of hinge k at x.
  double angle(ConstPoints x, int k) const;
  /// ∂θ/∂x_1 … ∂θ/∂x_4 of hinge k at x (zero where a triangle has no area).
  std::array<Eigen::Vector3d, 4> gradient(ConstPoints x, int k) const;

 private:
  struct Hinge {
    int p[4];
    double k, rest;
  };
  std::vector<Hinge> hinge_;
  double damping_;

  struct Angle;  // a hinge's θ and its gradient (triangle_bend.cpp)
  static Angle angleOf(const int* p, ConstPoints x);
  void recordPattern(ForceJacobian& J) const;
  void addHingeForce(const Hinge& h, const Angle& A, ConstPoints v, Points f) const;
  void addHingeJacobian(const Hinge& h, const Angle& A, ForceJacobian& J) const;
};

}  // namespace a3
