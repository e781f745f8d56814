#pragma once
// A symmetric sparse matrix of 3×3 blocks that stores only its upper triangle, laid out so
// that its product with a vector vectorizes.

#include <Eigen/Core>
#include <vector>

namespace a3 {

class ForceJacobian;

/// D⁻¹ for a diagonal block of a preconditioner, D symmetric positive definite in theory; the
/// inverse of its diagonal (1 where that is not positive) if round-off has made it singular.
Eigen::Matrix3d blockInverse(const Eigen::Matrix3d& D);

/// A = Aᵀ, n×n blocks of 3×3 (a 3n×3n matrix), for conjugate gradients, whose cost is the
/// product A p. Stored: the diagonal blocks, and the blocks (i, j) with j > i; those below the
/// diagonal are the transposes of those above (half the memory to read per product).
///
/// Vectors are component-major: element (a, i) (component a of particle i) is at a n + i.
/// Blocks above the diagonal are kept in runs of equal offset j - i and consecutive i (a
/// cloth grid gives about six runs per row of particles); within a run, each of the nine
/// entries of the blocks is a contiguous array, so the product walks unit-stride arrays. A
/// pattern whose runs are short (under 8 blocks on average) is multiplied row by row instead.
///
/// The pattern comes from a ForceJacobian (whose pattern must be symmetric, as pair forces
/// make it); values are then written block by block, and multiply() never allocates.
class SymmetricBlockMatrix {
 public:
  /// The blocks (i, j), j >= i, of J's pattern, every value zero.
  void setPattern(const ForceJacobian& J);

  int blockRows() const { return n_; }
  /// Stored blocks above the diagonal.
  int upperBlocks() const { return static_cast<int>(upperRow_.size()); }
  /// Where J's block k (J as given to setPattern) is stored among the upper blocks; -1 for
  /// blocks on or below the diagonal.
  int upperSlot(int jacobianBlock) const { return upperSlot_[jacobianBlock]; }

  void setDiagonal(int i, const Eigen::Matrix3d& D);
  void setUpper(int slot, const Eigen::Matrix3d& B);
  void addDiagonal(int i, const Eigen::Matrix3d& D);
  void addUpper(int slot, const Eigen::Matrix3d& B);
  /// Every block back to zero (the pattern stays).
  void setZero();
  Eigen::Matrix3d diagonal(int i) const;
  Eigen::Matrix3d upper(int slot) const;
  /// Block row and column of an upper slot.
  int upperRow(int slot) const { return upperRow_[slot]; }
  int upperColumn(int slot) const { return upperColumn_[slot]; }

  /// q = A p for component-major vectors of 3n; p and q must not overlap.
  void multiply(const double* p, double* q) const { multiply(p, q, 0, n_); }
  /// Rows [begin, end) of q = A p (q's other rows untouched): each entry the same bits as
  /// multiply() gives it, so ranges may run on different threads at once.
  void multiply(const double* p, double* q, int begin, int end) const;

  /// Both triangles as a dense matrix in particle-major order (row 3i + a), for tests.
  Eigen::MatrixXd toDense() const;

 private:
  struct Run {
    int slot;    ///< first upper slot of the run
    int length;  ///< blocks in the run
    int row;     ///< block row i of the first block
    int offset;  ///< j - i, the same for the whole run
  };
  // q = A p row by row, for a pattern without long runs (the coarse levels of
  // AggregationMultigrid): row i's upper slots rowEntry_[rowStart_[i] … rowStart_[i+1]),
  // those stored at (i, j) before rowSplit_[i], those stored at (j, i) from there.
  void multiplyByRows(const double* p, double* q, int begin, int end) const;
  // Where entry e = 3a + c of upper slot s is: entry-major for the runs, block-major by rows.
  std::size_t upperIndex(int e, int s) const {
    return byRows_ ? 9 * static_cast<std::size_t>(s) + e : e * upperRow_.size() + s;
  }

  int n_ = 0;
  std::vector<Run> runs_;
  bool byRows_ = false;
  std::vector<int> rowStart_, rowSplit_, rowEntry_;
  std::vector<int> upperSlot_;               // per Jacobian block
  std::vector<int> upperRow_, upperColumn_;  // per upper slot
  // Entry (a, c) of diagonal block i at diag_[(3a + c) n + i]; of upper slot s at
  // upper_[upperIndex(3a + c, s)].
  std::vector<double> diag_, upper_;
};

}  // namespace a3
