#pragma once
// An equality constraint C(x) = 0 on particle positions (a rod, a bead's wire): the rigid
// constraints of Witkin's "Constrained Dynamics" notes, held by a force computed in evalF
// (RigidConstraints, src/core/constraints/). Not to be confused with a3/projection.h, a
// correction after each step (the colliders).

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "a3/geometry.h"
#include "a3/state.h"

namespace a3 {

/// One scalar constraint at a state: its value, its gradient and the J̇ q̇ term. The gradient
/// is nonzero for at most two particles, so J = ∂C/∂x is stored by rows of two 3-vectors. A
/// row of one particle has j = i and gj = 0 (it then adds nothing twice).
struct ConstraintRow {
  int i = 0, j = 0;                              ///< the particles it touches
  Eigen::Vector3d gi = Eigen::Vector3d::Zero();  ///< ∂C/∂x_i
  Eigen::Vector3d gj = Eigen::Vector3d::Zero();  ///< ∂C/∂x_j
  double c = 0.0;                                ///< C(x)
  double jdotv = 0.0;  ///< J̇ q̇ = Σ_ab v_aᵀ (∂²C/∂x_a∂x_b) v_b

  /// Ċ = J q̇ = gi·v_i + gj·v_j
  double rate(ConstPoints v) const { return gi.dot(v.col(i)) + gj.dot(v.col(j)); }

  /// The row of a linear constraint on particle i: C = n·d (d = x_i - p), ∂C/∂x_i = n, J̇ q̇ = 0
  /// (a plane, a line's two rows, a circle's plane).
  void setLinear(int particle, const Eigen::Vector3d& n, const Eigen::Vector3d& d) {
    i = j = particle;
    c = n.dot(d);
    gi = n;
    gj.setZero();
    jdotv = 0.0;
  }
};

class BilateralConstraint {
 public:
  virtual ~BilateralConstraint() = default;
  /// A short name of the type ("rod", "circle", "plane", "line").
  virtual std::string_view name() const = 0;
  /// How many scalar constraints it is.
  virtual int rows() const = 0;
  /// The largest particle index it names (a system checks it against its particle count).
  virtual int lastParticle() const = 0;
  /// Writes its rows() rows of C, ∂C/∂x and J̇ q̇ at positions x and velocities v to out.
  virtual void evaluate(ConstPoints x, ConstPoints v, ConstraintRow* out) const = 0;
  /// The length its violation is measured against (a rod's length, a wire's radius).
  virtual double scale() const = 0;
  /// What it is, for messages ("rod between particles 0 and 1 of length 1").
  virtual std::string describe() const = 0;
  /// Adds what shows it to out (a rod's segment, a wire's polyline).
  virtual void draw(ConstPoints /*x*/, Geometry& /*out*/) const {}
};

}  // namespace a3
