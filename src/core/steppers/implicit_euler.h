#pragma once
// Linearized backward Euler for mechanical systems (Baraff & Witkin 1998, "Large Steps in
// Cloth Simulation").

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "a3/force_jacobian.h"
#include "a3/preconditioner.h"
#include "a3/time_stepper.h"
#include "linalg/aggregation_multigrid.h"
#include "linalg/symmetric_block_matrix.h"

namespace a3 {

class MechanicalSystem;
struct Residual;  // linalg/conjugate_gradients.h

/// One Newton step of backward Euler, v' = v + Δv, x' = x + h v', with
///   (M - h ∂F/∂v - h² ∂F/∂x) Δv = h (F + h ∂F/∂x v),
/// everything evaluated at the start of the step. The matrix (symmetric positive definite
/// because the effects keep -∂F/∂x and -∂F/∂v semidefinite) is a SymmetricBlockMatrix (upper
/// triangle of 3×3 blocks) whose pattern is built once per structure of the system
/// (MechanicalSystem::id and structureVersion) and refilled each step; Δv is found by conjugate
/// gradients preconditioned with the inverses of the diagonal 3×3 blocks (block Jacobi),
/// warm-started from the best combination of the last steps' Δv (setWarmStartHistory). Its
/// passes split over the threads a3/parallel.h allows; so do the force Jacobians
/// (MechanicalSystem::forcesAndJacobians), the filling of A and b, and the warm start's
/// products, with the same bits on any thread count. Pinned particles are eliminated exactly: their
/// Δv is the one their prescribed trajectory gives, their rows and columns become identity and move
/// to the right-hand side. Works only on a MechanicalSystem; takeStep throws std::invalid_argument
/// on any other system, and on one with rigid constraints (constraints/rigid_constraints.h), whose
/// force is not among those it linearizes.
class ImplicitEuler final : public TimeStepper {
 public:
  void takeStep(ParticleSystem& system, double h) override;
  int order() const override { return 1; }
  std::string_view name() const override { return "ImplicitEuler"; }

  /// CG stops when ||r|| <= max(relative ||b||, absolute Σm): absolute is a momentum per unit
  /// mass (m/s). The defaults are set by accuracy: at relative 1e-5 the solve's error moves the
  /// cloth by a few millionths of implicit Euler's own error (tests/core/implicit_euler_test).
  void setTolerance(double relative, double absolute = 1e-12) {
    relTol_ = relative;
    absTol_ = absolute;
  }
  /// At most this many CG iterations per step (0: ten times the dimension 3n; exact CG would
  /// finish within 3n, but round-off slows it on the ill-conditioned matrices of large steps).
  void setMaxIterations(int n) { maxIterations_ = n; }
  /// CG's first guess is the combination Δv₀ = V c of the Δv of the last k steps (the columns
  /// of V; those taken one after the other with this step's h, at most `steps` of them, 0 to
  /// 3) closest to this step's Δv in A's energy norm: (Vᵀ A V) c = Vᵀ b, a k × k system, for
  /// k more products with A (and one for the guess's residual, as from any guess). It contains
  /// every extrapolation of the last k Δv, which is close on a smooth motion; on a stiff cloth
  /// whose Δv alternate it is still no worse than the best multiple of the last one. The default is
  /// 3; 0 starts from Δv = 0. The solution's tolerance does not change.
  void setWarmStartHistory(int steps) { warmStartHistory_ = std::clamp(steps, 0, kHistory); }

  /// CG's preconditioner (a3/preconditioner.h): the inverses of A's diagonal 3×3 blocks
  /// (block Jacobi, the default), or one V-cycle of aggregation multigrid
  /// (linalg/aggregation_multigrid.h), whose iteration count grows far more slowly with the grid
  /// and the stiffness but whose iteration costs several products with A
  /// (docs/performance.md compares them).
  using Preconditioner = a3::Preconditioner;
  void setPreconditioner(Preconditioner p) { preconditioner_ = p; }
  void configure(const StepperOptions& options) override {
    setPreconditioner(options.preconditioner);
  }
  std::string_view preconditionerName() const override { return toString(preconditioner_); }
  Preconditioner preconditioner() const { return preconditioner_; }
  /// The multigrid hierarchy of the last step (empty before one under kMultigrid).
  const AggregationMultigrid& multigrid() const { return multigrid_; }

 private:
  // The stages of takeStep, in order.
  /// The system as a MechanicalSystem; throws std::invalid_argument unless it is one without
  /// rigid constraints.
  MechanicalSystem& mechanicalOf(ParticleSystem& system) const;
  void rebuildPattern(const MechanicalSystem& ms);
  /// F and the combined Jacobians -h² ∂F/∂x - h ∂F/∂v and (∂F/∂x) v at the start of the step.
  void jacobians(const MechanicalSystem& ms, double h);
  /// z_p = v_p(t + h) - v_p: the pins' prescribed Δv.
  void prescribePins(const MechanicalSystem& ms, double h);
  /// moved_j = Σ_p A_jp z_p: the pins' share of b.
  void movePins();
  /// A and b, the pins eliminated, their rows split over the threads (fillRows).
  void fill(const Eigen::VectorXd& m, double h);
  /// Rows [begin, end) of A, of its block inverses and of b, the pins eliminated (their share
  /// of b, moved_, already summed).
  void fillRows(int begin, int end, const Eigen::VectorXd& m, double h);
  /// False, the step failed, if |b| is not finite.
  bool checkRightHandSide(MechanicalSystem& ms, double h, double bNorm);
  /// Builds or refreshes the multigrid hierarchy for A (under kMultigrid).
  void prepareMultigrid(ConstPoints x);
  /// dv = the warm start (setWarmStartHistory) and r = b - A dv, the pins' entries prescribed.
  void warmStart(const MechanicalSystem& ms, double t, double h);
  /// dv = 0 but the pins' prescribed z, r = b but 0 at the pins.
  void startFromZero(const MechanicalSystem& ms);
  /// c with (Vᵀ A V) c = Vᵀ b over the free particles, V the last k steps' Δv.
  Eigen::Vector3d historyCoefficients(const MechanicalSystem& ms, int k);
  /// Preconditioned CG on A dv = b, starting from dv with residual r; returns the iterations
  /// taken.
  int solve(double target);
  /// False, the step failed, if the residual or Δv is not finite; records the solve in stats.
  bool checkSolution(MechanicalSystem& ms, double h, int iterations, double target);
  /// v' = v + Δv, x' = x + h v' into the system; Δv joins the history.
  void update(MechanicalSystem& ms, double h);
  /// Ends a step that cannot be computed: stats say why, the state becomes non-finite.
  void fail(MechanicalSystem& ms, double h, const char* why);

  /// q = A p, its rows split over the threads.
  void multiply(const double* p, double* q);
  // The solve's passes over the blocks [kb, ke) of particles (implicit_euler.cpp).
  /// s = B r with r·s (block Jacobi) and r·r, after Δv += α p, r -= α q when updating.
  void updateBlocks(int kb, int ke, double alpha, bool updating);
  /// r·s after the multigrid cycle has set s = B r.
  void residualDotsAfterCycle(int kb, int ke);
  /// q = A p with p·q.
  void productBlocks(int kb, int ke);
  /// p = s + β p.
  void directionBlocks(int kb, int ke, double beta);
  /// r·r and r·s over all blocks, s = B r (after Δv += α p, r -= α q when updating).
  Residual preconditioned(double alpha, bool updating);

  ForceJacobian J_;
  SymmetricBlockMatrix A_;
  std::vector<char> pinned_;      // per particle
  std::uint64_t seenSystem_ = 0;  // MechanicalSystem::id (0: none yet)
  unsigned seenVersion_ = 0;
  int seenParticles_ = -1;

  Eigen::Matrix3Xd F_, z_, moved_;  // forces, pins' prescribed Δv, pins' share of b (3×n)
  // The linear system's vectors, component-major (see SymmetricBlockMatrix).
  Eigen::VectorXd b_, dv_, r_, p_, q_, s_;
  // The Δv of the last kHistory steps (last_[0] the latest) and A times each; how many of
  // them are steps of equal h ending at historyEnd_.
  static constexpr int kHistory = 3;
  Eigen::VectorXd last_[kHistory], lastA_[kHistory];
  int history_ = 0;
  double historyEnd_ = 0.0, historyStep_ = 0.0;
  // The solve's sums per block of particles (implicit_euler.cpp).
  std::vector<double> pqPart_, rrPart_, rsPart_;
  Eigen::VectorXd blockInverse_;  // block Jacobi: A_ii⁻¹, entry (a, c) at (3a + c) n + i
  AggregationMultigrid multigrid_;
  bool multigridBuilt_ = false;  // for the current pattern
  State next_;

  double relTol_ = 1e-5;
  double absTol_ = 1e-12;
  int maxIterations_ = 0;
  int warmStartHistory_ = kHistory;
  Preconditioner preconditioner_ = Preconditioner::kBlockJacobi;
};

}  // namespace a3
