#pragma once
// The force Jacobians ∂F/∂x and ∂F/∂v of a mechanical system, as 3×3 blocks on a fixed pattern.

#include <Eigen/Core>
#include <vector>

namespace a3 {

/// ∂F/∂x and ∂F/∂v in block-sparse rows: block (i, j) holds ∂F_i/∂x_j (and ∂F_i/∂v_j), 3×3.
///
/// Two phases, so that effects describe their coupling once, in one method:
///  - recording (between beginPattern and endPattern): add*() calls only note which blocks
///    exist; the values passed are ignored. Diagonal blocks always exist.
///  - filling (after endPattern): add*() accumulate into those blocks; setZero() clears them.
/// Filling never allocates; adding to a block that was not recorded throws std::logic_error.
/// ∂F/∂v is stored only for the blocks some effect recorded with addDv (drag: the diagonal),
/// so the many spring blocks cost no velocity part.
class ForceJacobian {
 public:
  /// Starts recording the pattern of a system of n particles (forgets the old one).
  void beginPattern(int particles);
  /// Freezes the recorded pattern: blocks sorted by row, then column.
  void endPattern();
  bool recording() const { return recording_; }

  /// Every block back to zero (the pattern stays).
  void setZero();

  /// ∂F_i/∂x_j += K
  void addDx(int i, int j, const Eigen::Matrix3d& K);
  /// ∂F_i/∂v_j += D
  void addDv(int i, int j, const Eigen::Matrix3d& D);
  /// For a pair force F_i = g(x_i - x_j), F_j = -F_i with ∂F_i/∂x_i = K:
  /// ∂F_i/∂x_i += K, ∂F_j/∂x_j += K, ∂F_i/∂x_j -= K, ∂F_j/∂x_i -= K.
  void addPairDx(int i, int j, const Eigen::Matrix3d& K);
  /// The same for ∂F/∂v of a pair force F_i = g(v_i - v_j), F_j = -F_i (a damper).
  void addPairDv(int i, int j, const Eigen::Matrix3d& D);
  /// For an effect whose Jacobians are symmetric, both blocks of a pair with one look-up:
  /// ∂F_i/∂x_j += K and, for j != i, ∂F_j/∂x_i += Kᵀ; with D, the same for ∂F/∂v.
  void addSymmetric(int i, int j, const Eigen::Matrix3d& K, const Eigen::Matrix3d* D = nullptr);

  int particles() const { return n_; }
  /// Blocks of row i are rowBegin(i) … rowEnd(i)-1; column(k) is the particle j of block k.
  int rowBegin(int i) const { return rowStart_[i]; }
  int rowEnd(int i) const { return rowStart_[i + 1]; }
  int column(int k) const { return col_[k]; }
  int blockCount() const { return static_cast<int>(col_.size()); }
  const Eigen::Matrix3d& dx(int k) const { return dx_[k]; }
  /// ∂F_i/∂v_j of block k (zero for a block no effect recorded with addDv).
  const Eigen::Matrix3d& dv(int k) const;
  bool hasDv(int k) const { return dvSlot_[k] >= 0; }
  /// Index of block (i, j), or -1 when it is not in the pattern.
  int find(int i, int j) const;

 private:
  int slot(int i, int j) const;  // find() or throw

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
  std::vector<int> diagonal_;  // block (i, i) of each row
  std::vector<int> mirror_;    // per block (i, j): the block (j, i), or -1
  std::vector<int> dvSlot_;    // per block: its index in dv_, or -1
  std::vector<Eigen::Matrix3d> dx_, dv_;
};

}  // namespace a3
