#pragma once
// The rigid constraints of a mechanical system and the force that holds them (Witkin,
// "Constrained Dynamics", Physically Based Modeling course notes).
//
// With q the positions, W = M⁻¹ the inverse masses (0 for pinned particles), J = ∂C/∂q and
// a = W Q the acceleration every effect gives (the pins' prescribed one for pinned particles),
// the constraint force Q̂ = Jᵀ λ makes C̈ = J q̈ + J̇ q̇ = -k_s C - k_d Ċ:
//   (J W Jᵀ) λ = -J̇ q̇ - J a - k_s C - k_d Ċ,   q̈ = a + W Jᵀ λ.
// With k_s = k_d = 0 (the default) this is C̈ = 0: a state on C = 0 and Ċ = 0 stays on it
// under the exact flow, and a stepper's error drifts off it at the stepper's order; k_s and
// k_d (Witkin's feedback) pull the drift back as a damped spring would.
//
// MechanicalSystem::evalF adds the force after every effect and the pins, so every stepper
// that uses only evalF steps a constrained system unchanged: Euler, the trapezoidal rule, RK4
// and RK45 (their drift shrinks at their order), and symplectic Euler, whose velocity update
// v_{n+1} = v_n + h a(x_n, v_n) uses the constrained acceleration at the start of the step.
// Symplectic Euler is first order in the drift too, and its drift grows fast: J v_{n+1} =
// Ċ_n - h J̇ q̇ instead of Ċ_n, so x_{n+1} = x_n + h v_{n+1} moves C by -h² J̇ q̇ / 2 each
// step, a drift of about -h t J̇ q̇ / 2 after a time t (the bead at its default step leaves its
// wire by 10% within 10 s); with the projection of constraints/rigid_projection.h it holds to
// 1e-13. Implicit Euler is refused: it steps with F and ∂F/∂x from MechanicalSystem::forces, which
// the constraint force is not part of (it would need the constraint's own Jacobian); its takeStep
// throws std::invalid_argument naming the solver and the system (StepperInfo::rigidConstraints is
// false).
//
// The solve: J W Jᵀ is m × m for m scalar constraints, symmetric positive semidefinite and
// sparse (row k touches the rows sharing a particle with it). It is never formed
// (linalg/row_solver.h): conjugate gradients multiply by it as J (W (Jᵀ p)), preconditioned by its
// diagonal D, from λ = 0 (a warm start from the last evaluation's λ would make evalF's bits depend
// on what it evaluated before), until |r| <= max(relative |b|, absolute). Regularization: the
// matrix solved is J W Jᵀ + ε D (a relative compliance ε, 1e-14 by default), which is positive
// definite whenever D is: a redundant set (a duplicated rod) then has a unique λ, split evenly
// between the duplicates, and its force Jᵀ λ is the exact one to within ε. A row whose
// particles are all pinned (D_kk = 0) exerts no force and is left out (λ_k = 0). A conflicting
// set (constraints that disagree, or cannot hold at all) leaves part of the right-hand side
// unmet: the compliance absorbs it (ε D λ = b - J W Jᵀ λ), λ grows like |b| / ε but stays
// finite, and findDivergence names the conflict once the unmet share exceeds kConflictShare.
// Nothing here produces a NaN: a solve whose λ is not finite returns λ = 0 and says so.
//
// No allocation once built: the rows, the solver's vectors and its 3 × n scratch are sized by
// add().

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "a3/bilateral_constraint.h"

namespace a3 {

class RowSolver;  // linalg/row_solver.h

/// What a solve of (J W Jᵀ + ε D) y = b did.
struct RigidSolveStats {
  int iterations = 0;     ///< conjugate-gradient iterations
  double residual = 0.0;  ///< |b - (J W Jᵀ + ε D) y| at the end
  double target = 0.0;    ///< the residual it had to reach
  bool converged = true;  ///< residual <= target
  bool finite = true;     ///< y came out finite (otherwise it was set to 0)
  double rhs = 0.0;       ///< |b|
  /// |b - J W Jᵀ y| / |b|: the share of b the solution leaves unmet (the residual and what the
  /// compliance absorbed), about the tolerance for a consistent set and of order 1 for a
  /// conflicting one; 0 when |b - J W Jᵀ y| is within the absolute tolerance.
  double unmet = 0.0;
};

class RigidConstraints {
 public:
  /// The relative compliance ε (see the file comment): small enough that the error it makes
  /// in C̈, ε |b|, drifts less over 100 s than round-off does.
  static constexpr double kCompliance = 1e-14;
  /// findDivergence reports a conflict when a force solve leaves more than this share of its
  /// right-hand side unmet (RigidSolveStats::unmet): a consistent set leaves about the
  /// tolerance, a conflicting one a share of order 1.
  static constexpr double kConflictShare = 1e-6;
  /// findDivergence reports a constraint violated by more than this fraction of its scale (a
  /// rod 10% too long or short) as broken.
  static constexpr double kBrokenFraction = 0.1;
  /// findDivergence reports a constraint whose particles are all pinned and which is violated
  /// by more than this fraction of its scale: nothing can ever satisfy it.
  static constexpr double kPinnedFraction = 1e-9;

  /// Adds a constraint on a system of `particles` particles; throws std::invalid_argument if
  /// it names a particle outside them.
  void add(std::unique_ptr<BilateralConstraint> constraint, int particles);
  bool empty() const { return list_.empty(); }
  /// The number m of scalar constraints (rows of J).
  int rows() const { return static_cast<int>(rows_.size()); }
  const std::vector<std::unique_ptr<BilateralConstraint>>& list() const { return list_; }

  // --- parameters ---
  /// Witkin's feedback: C̈ = -k_s C - k_d Ċ instead of C̈ = 0 (k_s in 1/s², k_d in 1/s; both
  /// 0 by default). Throws std::invalid_argument unless both are finite and >= 0.
  void setFeedback(double stiffness, double damping);
  double stiffness() const { return stiffness_; }
  double damping() const { return damping_; }
  /// CG stops when |r| <= max(relative |b|, absolute); b is a constraint acceleration (m/s²).
  /// Defaults 1e-12 and 1e-13: a relative error δ in C̈ drifts like δ |b| t² / 2 without
  /// feedback, so the solve is made as exact as the double precision of J allows. Throws
  /// std::invalid_argument unless both are finite and >= 0, not both 0.
  void setTolerance(double relative, double absolute);
  /// The relative compliance ε (default kCompliance); throws unless finite and in (0, 1).
  void setCompliance(double epsilon);
  double compliance() const { return epsilon_; }
  /// At most this many CG iterations per solve (0: 10 m + 20, the default).
  void setMaxIterations(int iterations) { maxIterations_ = iterations > 0 ? iterations : 0; }

  // --- the force ---
  /// a += W Jᵀ λ with (J W Jᵀ + ε D) λ = -J̇ q̇ - J a - k_s C - k_d Ċ at (x, v): a holds the
  /// accelerations of every effect and the pins' prescribed ones, w the inverse masses.
  void addForces(ConstPoints x, ConstPoints v, const Eigen::VectorXd& w, Points a) const;

  // --- the linear algebra, shared with the projection (constraints/rigid_projection.h) ---
  /// Evaluates every row (C, J, J̇ q̇) at (x, v) into row(k).
  void evaluate(ConstPoints x, ConstPoints v) const;
  const ConstraintRow& row(int k) const { return rows_[k]; }
  /// Solves (J W Jᵀ + ε D) y = b on the rows last evaluated (b and y of size rows(), the
  /// caller's own vectors), from y = 0 or, with `warm`, from y as given (unless that guess is
  /// worse than 0).
  RigidSolveStats solve(const Eigen::VectorXd& w, const Eigen::VectorXd& b, Eigen::VectorXd& y,
                        bool warm) const;
  /// out += W Jᵀ y on the rows last evaluated.
  void addWeightedTranspose(const Eigen::VectorXd& w, const Eigen::VectorXd& y, Points out) const;
  /// The solver over the rows last evaluated, on the set's scratch (held by the caller).
  RowSolver rowSolver(const Eigen::VectorXd& w) const;
  /// The residual a solve of right-hand side b must reach, max(relative |b|, absolute), from
  /// bb = |b|², and its most iterations.
  double target(double bb) const;
  int iterationLimit() const;

  // --- what the last force evaluation did ---
  const RigidSolveStats& lastSolve() const { return last_; }
  /// Force solves and CG iterations since construction (or resetCounters).
  std::uint64_t solves() const { return solves_; }
  std::uint64_t iterations() const { return iterations_; }
  void resetCounters() { solves_ = iterations_ = 0; }
  /// λ of the last force evaluation.
  const Eigen::VectorXd& multipliers() const { return lambda_; }
  /// Forgets the last solve (a reset system reports as a fresh one).
  void restart() const {
    const auto guard = lockScratch();
    lambda_.setZero();
    last_ = RigidSolveStats{};
  }
  /// f += Jᵀ λ: the constraint force of the last evaluation, provided no other evaluation
  /// (evaluate, violation, findDivergence) came in between.
  void addConstraintForces(Points f) const;

  // --- diagnostics ---
  /// max_k |C_k(x)| (a length for every constraint type here).
  double violation(ConstPoints x) const;
  /// max_k |Ċ_k| = max_k |J_k v|.
  double rateViolation(ConstPoints x, ConstPoints v) const;
  /// A constraint that cannot hold or is broken, a conflicting set (a solve that left more than
  /// kConflictShare of its right-hand side unmet) or a multiplier that is not finite, or
  /// nothing. A solve that stopped short of its tolerance but met all but kConflictShare is
  /// no divergence: lastSolve().converged says so. Allocates only when it finds something.
  std::optional<std::string> findDivergence(ConstPoints x, const Eigen::VectorXd& w) const;
  /// Adds every constraint's drawing (rods, wires) to out.
  void draw(ConstPoints x, Geometry& out) const;

  /// Holds the set's scratch (its rows, the solver's vectors, the last solve's statistics) for
  /// one caller. addForces and the diagnostics take it themselves, the projection around its
  /// whole sequence of evaluate and solve: evaluations on several threads at once are safe, and
  /// take turns in the solve (a few rows; the springs of the same system run at once).
  std::unique_lock<std::mutex> lockScratch() const { return std::unique_lock<std::mutex>(lock_.m); }

 private:
  std::vector<std::unique_ptr<BilateralConstraint>> list_;
  std::vector<int> first_;  ///< each constraint's first row
  double stiffness_ = 0.0, damping_ = 0.0;
  double relTol_ = 1e-12, absTol_ = 1e-13;
  double epsilon_ = kCompliance;
  int maxIterations_ = 0;

  // Scratch, sized by add(): the rows; D and its inverse (0 for left-out rows), the force's
  // right-hand side, CG's residual, preconditioned residual, direction and product, the force's
  // multipliers; Σ_k ∂C_k/∂x_i p_k per particle.
  mutable std::vector<ConstraintRow> rows_;
  mutable Eigen::VectorXd diag_, inverse_, rhs_, r_, z_, p_, q_, lambda_;
  mutable Eigen::Matrix3Xd spread_;
  mutable RigidSolveStats last_;
  mutable std::uint64_t solves_ = 0, iterations_ = 0;
  struct MovableMutex {  // a moved set is a new one: it gets a lock of its own
    std::mutex m;
    MovableMutex() = default;
    MovableMutex(MovableMutex&&) noexcept {}
    MovableMutex& operator=(MovableMutex&&) noexcept { return *this; }
  };
  mutable MovableMutex lock_;
};

}  // namespace a3
