#pragma once
// Block Gauss-Seidel projection of distance rows (a3/distance_row.h) over paths, each path
// solved exactly by one Newton step: the position-based stepper's engine.

#include <Eigen/Core>
#include <vector>

#include "a3/distance_row.h"
#include "a3/state.h"

namespace a3 {

/// XPBD's update (Macklin, Mueller and Chentanez 2016, with their damping term) for a block of
/// rows: linearized at the current positions x,
///   ((I + Γ) J W Jᵀ + α̃) Δλ = -C - α̃ λ - Γ J (x - x₀),  α̃ = α / h²,  Γ = α c / h,
///   x += W Jᵀ Δλ,  λ += Δλ,
/// with W the inverse masses, x₀ the positions the substep started from and λ the rows'
/// multipliers over the substep (the rigid rows' start from a share of their last, begin()); a
/// unilateral row is active while C > 0 or λ < 0 and keeps λ <= 0 (it only pulls). The blocks are
/// paths: the rows are split into forests of paths (each particle that can move in at most two rows
/// of a forest, no cycle, and at most one pinned particle, of inverse mass 0, at an end of a path),
/// so that J W Jᵀ of a path is tridiagonal and positive definite, and is solved exactly (Thomas),
/// and the paths of a forest, which share no particle that moves, run in parallel: a correction
/// crosses a whole line of the cloth in one sweep, and the result is the same bits on any thread
/// count. One row alone is XPBD's row update: Δλ = (-C - α̃ λ - γ ∇C·(x - x₀)) / ((1 + γ) Σ w
/// |∇C|² + α̃).
class DistanceProjector {
 public:
  /// Splits the rows into forests of paths, the rows in their order given, each into the first
  /// forest it fits; rows whose both ends have inverse mass 0 are left out.
  void build(const std::vector<DistanceRow>& rows, const Eigen::VectorXd& inverseMasses);
  /// Starts a substep of length h at positions x: the rigid rows (compliance 0) start from
  /// kWarmStart times their last substep's λ, scaled to this one's length (λ ~ F h²), applied
  /// to x as x += W Jᵀ λ; every other λ = 0.
  void begin(double h, Points x);
  /// One sweep over every path, forest by forest, at positions x (updated in place); x0 the
  /// substep's start.
  void sweep(Points x, ConstPoints x0);

  int rows() const { return static_cast<int>(i_.size()); }
  int paths() const { return static_cast<int>(pathStart_.size()) - 1; }
  int forests() const { return static_cast<int>(forestStart_.size()) - 1; }
  /// Row k in path order (oriented along its path: row k's j is row k + 1's i within a path).
  DistanceRow row(int k) const;
  /// Path p is rows [pathStart(p), pathStart(p + 1)); forest f is paths [forestStart(f),
  /// forestStart(f + 1)).
  int pathStart(int p) const { return pathStart_[p]; }
  int forestStart(int f) const { return forestStart_[f]; }

  /// The share of a rigid row's multiplier carried into the next substep. One sweep a substep
  /// from λ = 0 leaves a row that carries a steady force F beyond its length by about
  /// F h² (w_i + w_j), and the cloth's weight reaches its pins through rows that carry it all:
  /// carried over, the sweep corrects only what changed. Measured on the default cloth falling
  /// from flat at 20 substeps (docs/cloth-models.md): the largest strain before the projections
  /// is 6.8% instead of 14.5% at 64 x 64 and 30% instead of 76% at 256 x 256. 0.75 held the
  /// 128 x 128 cloth a little better (8.7% against 10.1%) but is nearer the edge: the whole
  /// multiplier diverges there, and so did 0.9 with the elastic rows' multipliers carried too.
  static constexpr double kWarmStart = 0.5;
  /// Rows a block of a forest holds at least before it is split over threads.
  static constexpr int kMinRowsPerBlock = 2048;

 private:
  /// Solves paths [begin, end) in turn.
  void solvePaths(Points x, ConstPoints x0, int begin, int end);
  /// Solves rows [first, last) of one path.
  void solvePath(Points x, ConstPoints x0, int first, int last);

  std::vector<int> i_, j_;
  std::vector<double> rest_, compliance_, damping_, wi_, wj_, lambda_;
  std::vector<char> unilateral_;
  std::vector<int> pathStart_{0}, forestStart_{0};
  /// Per row: its direction n, its γ and the Thomas algorithm's scratch (rows of one path are
  /// contiguous, and paths run on one thread each).
  Eigen::Matrix3Xd n_;
  std::vector<double> super_, rhs_, gamma_;
  double invH_ = 0.0, invH2_ = 0.0;
};

}  // namespace a3
