#pragma once
// Provot's (1995) deformation constraint: no spring stretches beyond (1 + max) times its rest
// length, a projection after each step like the pins and the colliders.

#include <vector>

#include "a3/projection.h"
#include "a3/spring_kind.h"

namespace a3 {

class RowSolver;  // linalg/row_solver.h

class Springs;

struct StrainLimitParams {
  double max = 0.05;        ///< the largest stretch allowed, (|d| - r) / r
  int iterations = 32;      ///< sweeps over the springs at most per step
  bool shear = true;        ///< limit the shear springs as well as the structural ones
  double tolerance = 1e-3;  ///< sweeps stop when no spring is beyond (1 + tolerance) its limit
  /// After the sweeps, hold every spring still beyond its limit at it exactly (to round-off),
  /// by Gauss-Newton on the springs found (strain_limit.cpp; the cloth-provot scene). It
  /// costs ten to thirty times the sweeps, and its result is not a smooth function of the
  /// positions (which springs it holds can change with a small change of them); false (the
  /// default): the sweeps alone.
  bool exact = false;
  /// Also sweep tethers: each particle held within (1 + max) g of its nearest pinned
  /// particles, g its distance from them through the limited springs at rest (a "long range
  /// attachment", Kim et al. 2012). A bound every configuration within the limit already meets,
  /// so it forbids nothing; but it takes a hanging cloth's stretch back in one sweep, where the
  /// springs' sweeps carry a correction one spring further each (strain_limit.cpp). The
  /// cloth-provot scene turns them off: its exact stage, started from sweeps with tethers, left
  /// springs beyond the limit by more than round-off after 456 of the 2,000 steps of the
  /// 15 x 15 cloth's swing under r at h = 0.01 (4 under v), and after none without them.
  bool tethers = true;
  /// ρ of the Chebyshev semi-iterative acceleration of the sweeps (Wang 2015): an estimate of
  /// the plain sweeps' spectral radius, in [0, 1); 0 sweeps plainly. From the
  /// (kChebyshevDelay + 1)-th sweep on, x_{k+1} = x_{k-1} + ω_{k+1} (x̂_{k+1} - x_{k-1}), x̂ the
  /// plain sweep's result, ω rising from 2 / (2 - ρ²) towards 2 / (1 + sqrt(1 - ρ²)). At 0.9
  /// the hanging default cloth's largest strain after 32 sweeps a step is 5.7% instead of 6.6%
  /// at n = 15, and 12.5% instead of 23% at 64 (docs/cloth-models.md). ρ nearer 1 overshoots:
  /// at 0.95 the 15 x 15 cloth hanging under r at h = 0.01 breaks its mirror symmetry (by
  /// 1.7e-4 m within 5 s, where plain sweeps or ρ = 0.9 keep it to 1e-14), at 0.98 it trembles
  /// as it hangs. The cloth-provot scene sweeps plainly: its exact stage, started from
  /// accelerated sweeps, left a spring beyond the limit by more than round-off at step 227 of
  /// the 15 x 15 cloth's swing under r at h = 0.01.
  double chebyshev = 0.9;
  /// The largest ρ a scene may give: beyond it the overshoot can feed itself and give the
  /// cloth kinetic energy no force supplies, with every spring within its limit
  /// (tests/stability/strain_limit_test.cpp).
  static constexpr double kMaxChebyshev = 0.95;
};

/// After each step, every limited spring with |d| > (1 + max) r is shortened back to (1 + max) r
/// by moving its ends along d, in proportion to their inverse masses (pinned ends, of inverse
/// mass 0, never move; the momentum is kept), and so is every tether (params().tethers), by
/// moving its particle. Jacobi sweeps (see strain_limit.cpp), accelerated by Chebyshev's method
/// (params().chebyshev), repeat until no spring or tether is beyond its limit (to `tolerance` of
/// it) or the sweeps run out; then, when
/// `exact`, Gauss-Newton holds the springs still beyond it at their limit to round-off.
/// violation() tells how far beyond the worst one still is. The velocities then follow the
/// positions: each particle's v gains Δx / h, its total correction over the step's length, as
/// Provot does, so that a correction is not undone by the velocity that caused it. Projections may
/// run at once on any threads: the sweeps' and the exact stage's scratch is the calling thread's
/// own (no allocation once it has grown to the system).
class StrainLimit final : public Projection {
 public:
  /// Limits the structural (and shear) springs of `springs`; inverseMasses as the system's.
  StrainLimit(const Springs& springs, const Eigen::VectorXd& inverseMasses,
              const StrainLimitParams& p);
  std::string_view name() const override { return "strain limit"; }
  void project(Points x, Points v, ConstPoints start, double t, double h) const override;
  /// Every limited spring and tether as a unilateral rigid row at its limit, (1 + max) r.
  bool distanceRows(std::vector<DistanceRow>& out) const override;
  /// The largest stretch beyond the limit, max(0, (|d| - r)/r - max), over the limited springs.
  double violation(ConstPoints x) const override;
  /// The largest stretch (|d| - r)/r of a limited spring.
  double maxStrain(ConstPoints x) const;
  const StrainLimitParams& params() const { return p_; }
  /// The limited springs.
  int size() const { return springs_; }
  /// The tethers swept with them (params().tethers).
  int tethers() const { return static_cast<int>(i_.size()) - springs_; }
  struct Tether {
    int particle, pin;
    double length;  ///< g: |x_particle - x_pin| <= (1 + max) g
  };
  Tether tether(int k) const { return {i_[springs_ + k], j_[springs_ + k], rest_[springs_ + k]}; }

  /// What the last projection on this thread did.
  struct Stats {
    int sweeps = 0;            ///< Jacobi sweeps made
    int newtonIterations = 0;  ///< Gauss-Newton corrections of the exact stage
    int held = 0;              ///< springs the exact stage held at their limit
    int linearIterations = 0;  ///< conjugate-gradient iterations of those corrections
    double excess = 0.0;       ///< the exact stage's worst (|d| - L) / L left, when it ran
  };
  static const Stats& lastStats();

  /// The plain sweeps before Chebyshev's acceleration starts (params().chebyshev).
  static constexpr int kChebyshevDelay = 4;
  /// Gauss-Newton stops when no spring is beyond its limit L by more than kExactTolerance L.
  static constexpr double kExactTolerance = 1e-13;
  /// At most this many Gauss-Newton corrections,
  static constexpr int kNewtonIterations = 20;
  /// and at most this many CG iterations times rows per limited spring (the default cloth
  /// needs about 200 when it swings under RK4 at h = 0.01).
  static constexpr int kExactWork = 1000;
  /// The exact stage starts only from sweeps that left every spring within this much of its
  /// limit, (|d| - L) / L.
  static constexpr double kExactReach = 0.05;

 private:
  /// The views of the sweeps, and the exact stage's (strain_limit.cpp).
  struct Sweep;
  struct Exact;
  /// Jacobi sweeps, accelerated, until no spring is beyond (1 + tolerance) its limit or they run
  /// out; whether the last found no spring beyond its limit at all.
  bool sweeps(const Sweep& sw, Stats& stats) const;
  /// A sweep's proposals: Σ |p_k| p_k and Σ |p_k| per particle of the springs beyond their limit,
  /// p_a = -w_a/(w_a+w_b) (|d| - L) d/|d|; whether there were any, and `beyond` whether one is
  /// beyond (1 + tolerance) its limit.
  bool proposeCorrections(const Sweep& sw, bool& beyond) const;
  /// x̂ = x + Σ |p_k| p_k / Σ |p_k|, and x_{k+1} = x_{k-1} + ω (x̂ - x_{k-1}) when ω ≠ 1.
  void moveParticles(const Sweep& sw, double omega) const;

  /// The exact stage: x ← x + W Jᵀ δ, (J W Jᵀ + ε D) δ = -C on the springs beyond their limit.
  void holdExactly(Points x, Stats& stats) const;
  /// The held set: every spring once beyond its limit; returns the worst excess (|d| - L) / L.
  double holdBeyond(Points x, Exact& e) const;
  /// The stop rule: whether Gauss-Newton ends here (converged, hopeless or out of work); keeps
  /// the positions of least excess, and puts them back when it ends at worse ones.
  bool exactDone(Points x, Exact& e, double excess, int it) const;
  /// The rows of the held springs at x, C_k = |d_k| - L_k and g = ±n_k, n_k = d_k/|d_k|, and
  /// the solver over them.
  RowSolver linearize(Points x, Exact& e) const;
  /// CG's stop rule for a correction: r·r against |C|² = cc.
  bool enough(Exact& e, int it, double rr, double cc, double excess) const;

  /// Appends a limited pair: a and b kept within (1 + max) rest, moved by shares of wa, wb.
  void addLimited(int a, int b, double rest, double wa, double wb);
  /// Tethers from each particle to its nearest pinned particles, after the springs.
  void addTethers(const Eigen::VectorXd& inverseMasses);

  StrainLimitParams p_;
  int springs_ = 0;  ///< entries [0, springs_) are springs, the rest tethers
  std::vector<int> i_, j_;
  std::vector<double> limit_;   ///< (1 + max) r of each limited spring
  std::vector<double> limit2_;  ///< its square
  std::vector<double> rest_;
  std::vector<double> wi_, wj_;  ///< the ends' shares w_i / (w_i + w_j), w_j / (w_i + w_j)
  std::vector<double> w_;        ///< every particle's inverse mass, for the exact stage
};

}  // namespace a3
