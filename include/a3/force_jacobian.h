#pragma once
// The force Jacobians ∂F/∂x and ∂F/∂v of a mechanical system, as 3×3 blocks on a fixed pattern.

#include <Eigen/Core>
#include <vector>

#include "a3/state.h"

namespace a3 {

/// What a filled ForceJacobian keeps (chosen with its pattern).
enum class JacobianForm {
  kSeparate,  ///< ∂F/∂x and ∂F/∂v, every block of the pattern (dx(), dv())
  kCombined,  ///< α ∂F/∂x + β ∂F/∂v on and above the diagonal, and (∂F/∂x) v (sum(), dxTimesV())
};

/// ∂F/∂x and ∂F/∂v in block-sparse rows: block (i, j) holds ∂F_i/∂x_j (and ∂F_i/∂v_j), 3×3.
///
/// Two phases, so that effects describe their coupling once, in one method:
///  - recording (between beginPattern and endPattern): add*() calls only note which blocks
///    exist; the values passed are ignored. Diagonal blocks always exist.
///  - filling (after endPattern): add*() accumulate into those blocks; setZero() clears them.
/// Filling never allocates; adding to a block that was not recorded throws std::logic_error.
/// ∂F/∂v is stored only for the blocks some effect recorded with addDv (drag: the diagonal),
/// so the many spring blocks cost no velocity part.
///
/// The combined form keeps only what implicit Euler's matrix M - h ∂F/∂v - h² ∂F/∂x and its
/// right-hand side need: per block (i, j) with j >= i the sum S_ij = α ∂F_i/∂x_j + β ∂F_i/∂v_j
/// (α, β and the velocities v given by setCombination), and the product (∂F/∂x) v, summed as
/// the blocks are added. It keeps one block per coupled pair where the separate form keeps up
/// to four (∂F/∂x and ∂F/∂v at (i, j) and at (j, i)), and the matrix then reads no more than
/// that one. It takes ∂F/∂x and ∂F/∂v as symmetric, as they are for every effect here (pair
/// forces, the triangles' energies, drag): addSymmetric, addPairDx and addPairDv give both
/// halves, and a block addDx or addDv adds below the diagonal enters the product but not the
/// sums (its transpose, above, is expected from the same effect).
class ForceJacobian {
 public:
  /// Starts recording the pattern of a system of n particles (forgets the old one), to be
  /// filled in the given form.
  void beginPattern(int particles, JacobianForm form = JacobianForm::kSeparate);
  /// Freezes the recorded pattern: blocks sorted by row, then column.
  void endPattern();
  bool recording() const { return recording_; }

  /// Every block back to zero (the pattern stays); in the combined form the product too.
  void setZero();
  JacobianForm form() const { return form_; }
  /// The combined form's α, β and velocities (3 × n, kept by reference: they must outlive the
  /// filling) for the adds from now on; required before filling that form.
  void setCombination(double alpha, double beta, ConstPoints v);
  /// Whether setCombination has been called (the combined form can be filled).
  bool hasCombination() const { return v_ != nullptr; }

  /// ∂F_i/∂x_j += K
  void addDx(int i, int j, const Eigen::Matrix3d& K);
  /// ∂F_i/∂v_j += D
  void addDv(int i, int j, const Eigen::Matrix3d& D);
  /// For a pair force F_i = g(x_i - x_j), F_j = -F_i with ∂F_i/∂x_i = K:
  /// ∂F_i/∂x_i += K, ∂F_j/∂x_j += K, ∂F_i/∂x_j -= K, ∂F_j/∂x_i -= K.
  void addPairDx(int i, int j, const Eigen::Matrix3d& K);
  /// The same for ∂F/∂v of a pair force F_i = g(v_i - v_j), F_j = -F_i (a damper).
  void addPairDv(int i, int j, const Eigen::Matrix3d& D);
  /// Combined form, for a pair force: what addPairDv(i, j, *D) (when D) and then
  /// addPairDx(i, j, K) add, but only to the parts that belong to rows [begin, end): the
  /// sum's blocks (i, i), (j, j) and (min(i, j), max(i, j)) are rows i, j and min(i, j)'s, and
  /// (∂F/∂x v)_i and (∂F/∂x v)_j rows i and j's. So calls for disjoint row ranges may run at
  /// once on different threads, and each block gets the same terms in the same order as from
  /// addPairDv and addPairDx. The pair must have been recorded (by addPairDx, and by
  /// addPairDv when D is given): nothing is checked, and nothing is thrown.
  void addPairInRows(int i, int j, const Eigen::Matrix3d& K, const Eigen::Matrix3d* D, int begin,
                     int end);
  /// For an effect whose Jacobians are symmetric, both blocks of a pair with one look-up:
  /// ∂F_i/∂x_j += K and, for j != i, ∂F_j/∂x_i += Kᵀ; with D, the same for ∂F/∂v.
  void addSymmetric(int i, int j, const Eigen::Matrix3d& K, const Eigen::Matrix3d* D = nullptr);

  int particles() const { return n_; }
  /// Blocks of row i are rowBegin(i) … rowEnd(i)-1; column(k) is the particle j of block k.
  int rowBegin(int i) const { return rowStart_[i]; }
  int rowEnd(int i) const { return rowStart_[i + 1]; }
  int column(int k) const { return col_[k]; }
  int blockCount() const { return static_cast<int>(col_.size()); }
  /// Separate form: ∂F_i/∂x_j of block k.
  const Eigen::Matrix3d& dx(int k) const { return dx_[k]; }
  /// Separate form: ∂F_i/∂v_j of block k (zero for a block no effect recorded with addDv).
  const Eigen::Matrix3d& dv(int k) const;
  bool hasDv(int k) const { return dvSlot_[k] >= 0; }
  /// Combined form: S_ij = α ∂F_i/∂x_j + β ∂F_i/∂v_j of block k = (i, j), j >= i.
  const Eigen::Matrix3d& sum(int k) const { return sum_[half_[k]]; }
  /// Combined form: (∂F/∂x) v, one column per particle.
  const Eigen::Matrix3Xd& dxTimesV() const { return dxV_; }
  /// Index of block (i, j), or -1 when it is not in the pattern.
  int find(int i, int j) const;

 private:
  int slot(int i, int j) const;  // find() or throw
  // Combined form: the velocity of particle j (throws before setCombination).
  Eigen::Map<const Eigen::Vector3d> velocity(int j) const;

  int n_ = 0;
  bool recording_ = false;
  struct Record {
    int i, j;
    bool dv;  // recorded by addDv
    bool operator<(const Record& o) const { return i != o.i ? i < o.i : j < o.j; }
  };
  std::vector<Record> recorded_;
  std::vector<int> rowStart_{0};
  std::vector<int> col_;
  std::vector<int> diagonal_;             // block (i, i) of each row
  std::vector<int> mirror_;               // per block (i, j): the block (j, i), or -1
  std::vector<int> dvSlot_;               // per block: its index in dv_, or -1
  std::vector<Eigen::Matrix3d> dx_, dv_;  // separate form

  // Combined form: per block (i, j), the index in sum_ of block (min, max).
  JacobianForm form_ = JacobianForm::kSeparate;
  double alpha_ = 0.0, beta_ = 0.0;
  const double* v_ = nullptr;  // 3 × n, column-major
  std::vector<int> half_;
  std::vector<Eigen::Matrix3d> sum_;
  Eigen::Matrix3Xd dxV_;
};

}  // namespace a3
