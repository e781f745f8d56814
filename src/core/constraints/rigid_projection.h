#pragma once
// Drift control after each step: the positions and velocities put back onto C = 0 and Ċ = 0
// of a system's rigid constraints (constraints/rigid_constraints.h), as the colliders are.

#include <Eigen/Core>

#include "a3/projection.h"
#include "constraints/rigid_constraints.h"

namespace a3 {
class MechanicalSystem;
}

namespace a3 {

/// What the last projection did.
struct RigidProjectionStats {
  int newtonIterations = 0;    ///< position corrections made
  double violation = 0.0;      ///< max |C| after them
  bool converged = true;       ///< max |C| <= the tolerance
  int velocityIterations = 0;  ///< CG iterations of the velocity correction
};

/// A post-step Constraint (a3/constraint.h) for the rigid constraints:
///  - positions: Gauss-Newton on C(x) = 0 with the mass-weighted smallest correction,
///      x ← x + W Jᵀ δ,  (J W Jᵀ + ε D) δ = -C(x),
///    until max |C| <= tolerance (at most `iterations` times; it converges quadratically, one
///    or two corrections after a step);
///  - velocities: the closest velocity in the kinetic-energy norm with J v = 0,
///      v ← v + W Jᵀ μ,  (J W Jᵀ + ε D) μ = -J v,
///    at the corrected positions.
/// Pinned particles (W = 0) never move: they are first put on their prescribed trajectory (as
/// MechanicalSystem::project does again after every constraint), so that the rods to them are
/// measured from where they will be. Both solves are those of RigidConstraints (conjugate
/// gradients, no allocation). It reads the system it is made for through the reference it
/// holds: that system must outlive it (as it does when it owns it, by addConstraint).
class RigidProjection final : public Projection {
 public:
  /// Throws std::invalid_argument unless tolerance > 0 and iterations >= 1.
  explicit RigidProjection(const MechanicalSystem& system, double tolerance = 1e-13,
                           int iterations = 10);
  std::string_view name() const override { return "rigid projection"; }
  void project(Points x, Points v, ConstPoints start, double t, double h) const override;
  /// max_k |C_k(x)|.
  double violation(ConstPoints x) const override { return set_.violation(x); }
  const RigidProjectionStats& lastProjection() const { return stats_; }

 private:
  const MechanicalSystem& system_;
  const RigidConstraints& set_;
  const Eigen::VectorXd& w_;
  double tolerance_;
  int iterations_;
  mutable Eigen::VectorXd rhs_, y_;  // sized on the first projection
  mutable RigidProjectionStats stats_;
};

}  // namespace a3
