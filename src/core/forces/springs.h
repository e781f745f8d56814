#pragma once
// A set of Hookean springs, stored structure-of-arrays.

#include <Eigen/Core>
#include <atomic>
#include <mutex>
#include <vector>

#include "a3/effect.h"
#include "a3/spring_kind.h"

namespace a3 {

/// Springs whose ends are (a + q, a + q + offset) for q = 0 … length-1 (Springs' plan). A run
/// may hold idle slots (stiffness and damping 0: a force of exactly ±0) where short runs of one
/// offset were joined into one across the gaps between them.
struct SpringRun {
  int spring;  ///< first slot of the run in plan order
  int length;
  int first;     ///< particle a of the run's first slot
  int offset;    ///< b - a, the same for every slot of the run
  bool uniform;  ///< every slot of the run has the rest length and stiffness of its first
  /// The b-ends of the run are summed before its a-ends (the order the runs it joins had).
  bool bEndsFirst;
};

/// Springs evaluate by particle range (effect.h): MechanicalSystem splits the particles over
/// threads; addForces is serial. The forces are the same, bit for bit, however the particles
/// are cut into ranges. Evaluations may run at once on any threads: each gathers its range
/// into the calling thread's own structure-of-arrays scratch (no allocation once it has grown
/// to the system), and the plan, built on the first evaluation after add(), is built once
/// (under a lock) and only read after. add() must not run during an evaluation.
class Springs final : public Effect {
 public:
  std::string_view name() const override { return "springs"; }

  /// Adds a spring between particles i and j, with a damper of coefficient `damping` along it
  /// (0: none); returns its index.
  int add(int i, int j, double restLength, double stiffness, SpringKind kind, double damping = 0.0);

  /// F_i = -k (|d| - r) d/|d| - c ((v_i - v_j)·u) u, F_j = -F_i, with d = x_i - x_j and
  /// u = d/|d|. A spring of (near) zero length pushes along no direction: its force is
  /// -k d (1 - r/|d|) with r/|d| taken as 0 when |d| = 0, so it is finite and continuous for
  /// r = 0, and its damper does nothing. Without any damper (every c = 0) the kernel reads no
  /// velocity at all.
  void addForces(ConstPoints x, ConstPoints v, double t, Points f) const override;

  bool splitsByParticle() const override { return true; }
  /// Copies the positions of [begin, end) and of the particles within reach of it (the
  /// largest |j - i| of a spring) into the thread's structure-of-arrays scratch, then sums
  /// the forces of every spring with an end in [begin, end) onto that end.
  void addRangeForces(ConstPoints x, ConstPoints v, double t, Points f, int begin,
                      int end) const override;

  /// A spring longer than kTornStretch times its rest length (a3/divergence.h).
  std::optional<std::string> findDivergence(ConstPoints x) const override;

  /// U = Σ ½ k (|d| - r)²
  double potentialEnergy(ConstPoints x, double t) const override;

  /// ∂F_i/∂x_i = -k [u uᵀ + max(0, 1 - r/|d|) (I - u uᵀ)], u = d/|d| (and ∂F_i/∂x_j = -that);
  /// the clamp keeps -∂F/∂x positive semidefinite (see springs.cpp). ∂F_i/∂v_i = -c u uᵀ for
  /// damped springs.
  void addJacobians(ConstPoints x, ConstPoints v, double t, ForceJacobian& J) const override;
  bool splitsJacobiansByParticle() const override { return true; }
  /// The parts of rows [begin, end) of every spring with an end among them, in spring order.
  void addRangeJacobians(ConstPoints x, ConstPoints v, double t, ForceJacobian& J, int begin,
                         int end) const override;

  /// Each spring as an elastic row of compliance 1/k with its damper; springs of stiffness 0
  /// and no damper are left out. False (and no rows) if a spring has a damper but stiffness 0.
  bool distanceRows(std::vector<DistanceRow>& out) const override;

  int size() const { return static_cast<int>(i_.size()); }
  int count(SpringKind kind) const;
  int first(int s) const { return i_[s]; }
  int second(int s) const { return j_[s]; }
  double restLength(int s) const { return rest_[s]; }
  double stiffness(int s) const { return k_[s]; }
  double damping(int s) const { return c_[s]; }
  SpringKind kind(int s) const { return kind_[s]; }

 private:
  // Spring s's ∂F/∂x block K and its damper's ∂F/∂v block D at its first end (springs.cpp).
  void pairJacobians(int s, ConstPoints x, Eigen::Matrix3d& K, Eigen::Matrix3d& D) const;

  std::vector<int> i_, j_;
  std::vector<double> rest_, k_, c_;
  bool damped_ = false;  ///< some spring has a damper
  std::vector<SpringKind> kind_;

  // --- the evaluation plan (built on the first evaluation after add) ---
  // Springs whose ends are (a + q, a + q + offset) for q = 0 … length-1 form a run: the cloth
  // grid makes about 4n runs of n springs, so the kernel reads positions with unit stride
  // instead of gathering them. Plan order is by (offset, first particle). Short runs of one
  // offset are then joined across the gaps between them (idle slots fill the gaps) where that
  // keeps the order in which each particle's forces are summed: on a small cloth the calls per
  // run, not the springs, cost the most.
  using Run = SpringRun;
  /// Builds the plan unless it is built: the first of the evaluations that start at once builds
  /// it under planLock_ while the others wait; planned_ (release/acquire) then publishes it, and
  /// from there on it is only read.
  void ensurePlanned() const;
  void plan() const;
  // The stages of plan (springs.cpp): the springs sorted, their runs, the slots' parameters.
  std::vector<int> planOrder() const;
  std::vector<Run> runsOf(const std::vector<int>& order) const;
  void fillSlots(const std::vector<int>& slotSpring) const;

  mutable std::mutex planLock_;
  mutable std::atomic<bool> planned_{false};
  mutable std::vector<Run> runs_;
  mutable std::vector<double> planRest_, planK_;  ///< rest length and stiffness, per slot
  mutable std::vector<double> planC_;             ///< damping, per slot (when damped_)
  mutable int reach_ = 0;                         ///< the largest |j - i| of a spring
};

}  // namespace a3
