#pragma once
// Linearized backward Euler for mechanical systems (Baraff & Witkin 1998, "Large Steps in
// Cloth Simulation").

#include <Eigen/SparseCore>
#include <vector>

#include "a3/force_jacobian.h"
#include "a3/time_stepper.h"

namespace a3 {

class MechanicalSystem;

/// One Newton step of backward Euler, v' = v + Δv, x' = x + h v', with
///   (M - h ∂F/∂v - h² ∂F/∂x) Δv = h (F + h ∂F/∂x v),
/// everything evaluated at the start of the step. The matrix (symmetric positive definite
/// because the effects keep -∂F/∂x and -∂F/∂v semidefinite) is an Eigen sparse matrix whose
/// pattern is built once per structure of the system (MechanicalSystem::structureVersion) and
/// refilled each step; Δv is found by a Jacobi-preconditioned conjugate gradient warm-started
/// from the previous step's Δv. Pinned particles are eliminated exactly: their Δv is the one
/// their prescribed trajectory gives, their rows and columns become identity and move to the
/// right-hand side. Works only on a MechanicalSystem; takeStep throws std::invalid_argument on
/// any other system.
class ImplicitEuler final : public TimeStepper {
 public:
  void takeStep(ParticleSystem& system, double h) override;
  int order() const override { return 1; }
  std::string_view name() const override { return "ImplicitEuler"; }

  /// CG stops when ||r|| <= max(relative ||b||, absolute Σm): absolute is a momentum per unit
  /// mass (m/s), so the default 1e-12 leaves errors in Δv far below anything visible.
  void setTolerance(double relative, double absolute = 1e-12) {
    relTol_ = relative;
    absTol_ = absolute;
  }
  /// At most this many CG iterations per step (0: ten times the dimension 3n; exact CG would
  /// finish within 3n, but round-off slows it on the ill-conditioned matrices of large steps).
  void setMaxIterations(int n) { maxIterations_ = n; }

 private:
  void rebuildPattern(const MechanicalSystem& ms);
  /// Preconditioned CG on A dv = b, starting from dv; returns the iterations taken.
  int solve(double target);

  ForceJacobian J_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> A_;
  std::vector<int> blockOffset_;  // per block k and row a: index of A(3i+a, 3j) in A's values
  std::vector<char> pinned_;      // per particle
  const MechanicalSystem* seen_ = nullptr;
  unsigned seenVersion_ = 0;
  int seenParticles_ = -1;

  Eigen::Matrix3Xd F_, JxV_, z_;  // forces, ∂F/∂x v, prescribed Δv of pins (3×n)
  Eigen::VectorXd b_, dv_, r_, p_, q_, s_, invDiag_;
  State next_;

  double relTol_ = 1e-9;
  double absTol_ = 1e-12;
  int maxIterations_ = 0;
};

}  // namespace a3
