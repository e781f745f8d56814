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
  /// `share` times their last substep's λ, scaled to this one's length (λ ~ F h²), applied to
  /// x as x += W Jᵀ λ; every other λ = 0.
  void begin(double h, Points x, double share);
  /// One sweep over every path, forest by forest, at positions x (updated in place); x0 the
  /// substep's start.
  void sweep(Points x, ConstPoints x0);

  int rows() const { return static_cast<int>(rows_.size()); }
  int paths() const { return static_cast<int>(pathStart_.size()) - 1; }
  int forests() const { return static_cast<int>(forestStart_.size()) - 1; }
  /// Row k in path order (oriented along its path: row k's j is row k + 1's i within a path).
  DistanceRow row(int k) const;
  /// Path p is rows [pathStart(p), pathStart(p + 1)); forest f is paths [forestStart(f),
  /// forestStart(f + 1)).
  int pathStart(int p) const { return pathStart_[p]; }
  int forestStart(int f) const { return forestStart_[f]; }

  /// Rows a block of a forest holds at least before it is split over threads.
  static constexpr int kMinRowsPerBlock = 2048;
  /// Paths of a forest solved in lockstep, so that one path's chain of divisions (the Thomas
  /// algorithm's) overlaps the others': a 128 x 128 cloth's step is 7% faster than one at a time.
  static constexpr int kLanes = 4;

 private:
  /// A row of a path being solved: its direction n, its γ and the Thomas algorithm's
  /// coefficients (the calling thread's scratch, kLanes paths of at most longestPath_ rows).
  struct PathRow {
    Eigen::Vector3d n;
    double super, rhs, gamma;
  };
  /// Solves paths [begin, end), kLanes at a time.
  void solvePaths(Points x, ConstPoints x0, int begin, int end);
  /// Rows [first, last) of one path at x into s, its scratch: the system of its Newton step.
  void prepare(ConstPoints x, ConstPoints x0, int first, int last, PathRow* s) const;
  /// Solves the prepared systems of paths [path, path + lanes) and moves x by their Δλ.
  void eliminate(Points x, int path, int lanes, PathRow* scratch);
  /// A row as the sweep reads it: its ends, its rest length and its material (what rows
  /// share is kept once); rows are in path order, so that a sweep reads them in turn.
  struct Row {
    int i, j, material;
    double rest;
  };
  /// What rows share: compliance, damping and kind; and this substep's α̃ = α / h² and
  /// γ = α c / h (begin()).
  struct Material {
    double compliance, damping;
    bool unilateral;
    double alphaTilde, gamma;
  };

  std::vector<Row> rows_;
  std::vector<double> lambda_;
  std::vector<Material> materials_;
  Eigen::VectorXd w_;  ///< the inverse masses
  std::vector<int> pathStart_{0}, forestStart_{0};
  int longestPath_ = 0;
  double invH2_ = 0.0;
};

}  // namespace a3
