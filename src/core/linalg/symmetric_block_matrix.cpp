#include "linalg/symmetric_block_matrix.h"

#include <Eigen/LU>
#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "a3/force_jacobian.h"
#include "parallel/kernel_clones.h"

namespace a3 {

namespace {
// Blocks per chunk of a run: the chunk's nine value arrays (9 × 256 doubles) stay in the L1
// cache between the two passes over it.
constexpr int kChunk = 256;

// Nine entries of `count` blocks: e[3a + c][t] is entry (a, c) of block t.
struct Entries {
  const double* e[9];
};

// q_i = D_i p_i for i in [0, count).
A3_KERNEL_BODY void diagonalProductBody(Entries d, const double* __restrict px,
                                        const double* __restrict py, const double* __restrict pz,
                                        double* __restrict qx, double* __restrict qy,
                                        double* __restrict qz, int count) {
  for (int i = 0; i < count; ++i) {
    qx[i] = d.e[0][i] * px[i] + d.e[1][i] * py[i] + d.e[2][i] * pz[i];
    qy[i] = d.e[3][i] * px[i] + d.e[4][i] * py[i] + d.e[5][i] * pz[i];
    qz[i] = d.e[6][i] * px[i] + d.e[7][i] * py[i] + d.e[8][i] * pz[i];
  }
}
A3_KERNEL_CLONES(diagonalProduct, diagonalProductBody)

// q_t += B_t p_t for t in [0, count): with p at the blocks' columns and q at their rows this
// is the upper triangle's share, q_i += A_ij p_j.
A3_KERNEL_BODY void blockProductBody(Entries b, const double* __restrict px,
                                     const double* __restrict py, const double* __restrict pz,
                                     double* __restrict qx, double* __restrict qy,
                                     double* __restrict qz, int count) {
  for (int t = 0; t < count; ++t) {
    qx[t] += b.e[0][t] * px[t] + b.e[1][t] * py[t] + b.e[2][t] * pz[t];
    qy[t] += b.e[3][t] * px[t] + b.e[4][t] * py[t] + b.e[5][t] * pz[t];
    qz[t] += b.e[6][t] * px[t] + b.e[7][t] * py[t] + b.e[8][t] * pz[t];
  }
}
A3_KERNEL_CLONES(blockProduct, blockProductBody)

// q_t += B_tᵀ p_t: with p at the blocks' rows and q at their columns, the lower triangle's
// share, q_j += A_ijᵀ p_i.
A3_KERNEL_BODY void transposedBlockProductBody(Entries b, const double* __restrict px,
                                               const double* __restrict py,
                                               const double* __restrict pz, double* __restrict qx,
                                               double* __restrict qy, double* __restrict qz,
                                               int count) {
  for (int t = 0; t < count; ++t) {
    qx[t] += b.e[0][t] * px[t] + b.e[3][t] * py[t] + b.e[6][t] * pz[t];
    qy[t] += b.e[1][t] * px[t] + b.e[4][t] * py[t] + b.e[7][t] * pz[t];
    qz[t] += b.e[2][t] * px[t] + b.e[5][t] * py[t] + b.e[8][t] * pz[t];
  }
}
A3_KERNEL_CLONES(transposedBlockProduct, transposedBlockProductBody)
}  // namespace

Eigen::Matrix3d blockInverse(const Eigen::Matrix3d& D) {
  Eigen::Matrix3d inverse;
  bool invertible = false;
  D.computeInverseWithCheck(inverse, invertible, 1e-300);
  if (invertible && inverse.allFinite()) return inverse;
  inverse.setZero();
  for (int a = 0; a < 3; ++a) inverse(a, a) = D(a, a) > 0.0 ? 1.0 / D(a, a) : 1.0;
  return inverse;
}

void SymmetricBlockMatrix::setPattern(const ForceJacobian& J) {
  n_ = J.particles();
  // The upper blocks, ordered by (offset, row): runs of consecutive rows become contiguous.
  struct Upper {
    int offset, row, block;
  };
  std::vector<Upper> upper;
  for (int i = 0; i < n_; ++i) {
    if (J.find(i, i) < 0)
      throw std::logic_error("symmetric block matrix: a missing diagonal block");
    for (int k = J.rowBegin(i); k < J.rowEnd(i); ++k) {
      const int j = J.column(k);
      if (J.find(j, i) < 0)
        throw std::logic_error("symmetric block matrix: the Jacobian's pattern is not symmetric");
      if (j > i) upper.push_back({j - i, i, k});
    }
  }
  std::sort(upper.begin(), upper.end(), [](const Upper& a, const Upper& b) {
    return a.offset != b.offset ? a.offset < b.offset : a.row < b.row;
  });
  const int m = static_cast<int>(upper.size());
  runs_.clear();
  for (int s = 0; s < m; ++s) {
    const Upper& u = upper[s];
    if (!runs_.empty() && runs_.back().offset == u.offset &&
        runs_.back().row + runs_.back().length == u.row)
      ++runs_.back().length;
    else
      runs_.push_back({s, 1, u.row, u.offset});
  }
  // Short runs: row by row, the blocks in row order (each row's then read in one sweep).
  byRows_ = m > 0 && static_cast<int>(runs_.size()) * 8 > m;
  if (byRows_) {
    runs_.clear();
    std::sort(upper.begin(), upper.end(), [](const Upper& a, const Upper& b) {
      return a.row != b.row ? a.row < b.row : a.offset < b.offset;
    });
  }
  upperSlot_.assign(J.blockCount(), -1);
  upperRow_.resize(m);
  upperColumn_.resize(m);
  for (int s = 0; s < m; ++s) {
    const Upper& u = upper[s];
    upperSlot_[u.block] = s;
    upperRow_[s] = u.row;
    upperColumn_[s] = u.row + u.offset;
  }
  diag_.assign(9 * static_cast<std::size_t>(n_), 0.0);
  upper_.assign(9 * static_cast<std::size_t>(m), 0.0);
  rowStart_.assign(byRows_ ? n_ + 1 : 0, 0);
  rowSplit_.assign(byRows_ ? n_ : 0, 0);
  rowEntry_.assign(byRows_ ? 2 * m : 0, 0);
  if (byRows_) {
    // Row i: the blocks stored at (i, j) first, then those stored at (j, i).
    std::vector<int> stored(n_, 0);
    for (int s = 0; s < m; ++s) {
      ++stored[upperRow_[s]];
      ++rowStart_[upperRow_[s] + 1];
      ++rowStart_[upperColumn_[s] + 1];
    }
    std::partial_sum(rowStart_.begin(), rowStart_.end(), rowStart_.begin());
    std::vector<int> fill(rowStart_.begin(), rowStart_.end() - 1), fillTransposed(n_);
    for (int i = 0; i < n_; ++i) fillTransposed[i] = rowSplit_[i] = rowStart_[i] + stored[i];
    for (int s = 0; s < m; ++s) {
      rowEntry_[fill[upperRow_[s]]++] = s;
      rowEntry_[fillTransposed[upperColumn_[s]]++] = s;
    }
  }
}

void SymmetricBlockMatrix::setDiagonal(int i, const Eigen::Matrix3d& D) {
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) diag_[(3 * a + c) * static_cast<std::size_t>(n_) + i] = D(a, c);
}

void SymmetricBlockMatrix::setUpper(int slot, const Eigen::Matrix3d& B) {
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) upper_[upperIndex(3 * a + c, slot)] = B(a, c);
}

void SymmetricBlockMatrix::addDiagonal(int i, const Eigen::Matrix3d& D) {
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) diag_[(3 * a + c) * static_cast<std::size_t>(n_) + i] += D(a, c);
}

void SymmetricBlockMatrix::addUpper(int slot, const Eigen::Matrix3d& B) {
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) upper_[upperIndex(3 * a + c, slot)] += B(a, c);
}

void SymmetricBlockMatrix::setZero() {
  std::fill(diag_.begin(), diag_.end(), 0.0);
  std::fill(upper_.begin(), upper_.end(), 0.0);
}

Eigen::Matrix3d SymmetricBlockMatrix::diagonal(int i) const {
  Eigen::Matrix3d D;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) D(a, c) = diag_[(3 * a + c) * static_cast<std::size_t>(n_) + i];
  return D;
}

Eigen::Matrix3d SymmetricBlockMatrix::upper(int slot) const {
  Eigen::Matrix3d B;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) B(a, c) = upper_[upperIndex(3 * a + c, slot)];
  return B;
}

// q = A p: q_i = D_i p_i + Σ_{j>i} A_ij p_j + Σ_{j<i} A_jiᵀ p_j. Each run (rows i0 … i0+L-1,
// columns i0+o …) gives its two shares in chunks: the upper one onto rows, then the lower one
// onto columns (the two never write the same element within one pass). Rows [begin, end) take
// the same chunks, each pass cut to them, so every entry sums its terms in the same order
// whatever the range.
void SymmetricBlockMatrix::multiply(const double* p, double* q, int begin, int end) const {
  if (byRows_) {
    multiplyByRows(p, q, begin, end);
    return;
  }
  const std::size_t n = n_, m = upperRow_.size();
  const double *px = p, *py = p + n, *pz = p + 2 * n;
  double *qx = q, *qy = q + n, *qz = q + 2 * n;
  Entries d;
  for (int e = 0; e < 9; ++e) d.e[e] = diag_.data() + e * n + begin;
  diagonalProduct(d, px + begin, py + begin, pz + begin, qx + begin, qy + begin, qz + begin,
                  end - begin);
  for (const Run& run : runs_) {
    // Rows run.row … and columns run.row + offset … meet [begin, end) only in this span of t.
    const int first = std::max(0, begin - run.row - run.offset);
    const int last = std::min(run.length, end - run.row);
    for (int t0 = first - first % kChunk; t0 < last; t0 += kChunk) {
      const int t1 = std::min(t0 + kChunk, run.length);
      const int i = run.row, j = i + run.offset;
      // The chunk's blocks t0 … t1-1: rows i + t and columns j + t inside [begin, end).
      const int r0 = std::max(t0, begin - i), r1 = std::min(t1, end - i);
      const int c0 = std::max(t0, begin - j), c1 = std::min(t1, end - j);
      Entries b;
      if (r0 < r1) {
        for (int e = 0; e < 9; ++e) b.e[e] = upper_.data() + e * m + run.slot + r0;
        blockProduct(b, px + j + r0, py + j + r0, pz + j + r0, qx + i + r0, qy + i + r0,
                     qz + i + r0, r1 - r0);
      }
      if (c0 < c1) {
        for (int e = 0; e < 9; ++e) b.e[e] = upper_.data() + e * m + run.slot + c0;
        transposedBlockProduct(b, px + i + c0, py + i + c0, pz + i + c0, qx + j + c0, qy + j + c0,
                               qz + j + c0, c1 - c0);
      }
    }
  }
}

// q_i = D_i p_i + Σ_j B p_j over row i's blocks, B = A_ij stored at (i, j) or A_jiᵀ.
void SymmetricBlockMatrix::multiplyByRows(const double* p, double* q, int begin, int end) const {
  const std::size_t n = n_;
  const double* d = diag_.data();
  const double* u = upper_.data();
  for (int i = begin; i < end; ++i) {
    const double px = p[i], py = p[n + i], pz = p[2 * n + i];
    double qx = d[i] * px + d[n + i] * py + d[2 * n + i] * pz;
    double qy = d[3 * n + i] * px + d[4 * n + i] * py + d[5 * n + i] * pz;
    double qz = d[6 * n + i] * px + d[7 * n + i] * py + d[8 * n + i] * pz;
    for (int k = rowStart_[i]; k < rowSplit_[i]; ++k) {  // A_ij, stored at (i, j)
      const int s = rowEntry_[k], j = upperColumn_[s];
      const double* e = u + 9 * static_cast<std::size_t>(s);
      const double bx = p[j], by = p[n + j], bz = p[2 * n + j];
      qx += e[0] * bx + e[1] * by + e[2] * bz;
      qy += e[3] * bx + e[4] * by + e[5] * bz;
      qz += e[6] * bx + e[7] * by + e[8] * bz;
    }
    for (int k = rowSplit_[i]; k < rowStart_[i + 1]; ++k) {  // A_jiᵀ, stored at (j, i)
      const int s = rowEntry_[k], j = upperRow_[s];
      const double* e = u + 9 * static_cast<std::size_t>(s);
      const double bx = p[j], by = p[n + j], bz = p[2 * n + j];
      qx += e[0] * bx + e[3] * by + e[6] * bz;
      qy += e[1] * bx + e[4] * by + e[7] * bz;
      qz += e[2] * bx + e[5] * by + e[8] * bz;
    }
    q[i] = qx, q[n + i] = qy, q[2 * n + i] = qz;
  }
}

Eigen::MatrixXd SymmetricBlockMatrix::toDense() const {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(3 * n_, 3 * n_);
  for (int i = 0; i < n_; ++i) out.block<3, 3>(3 * i, 3 * i) = diagonal(i);
  for (int s = 0; s < upperBlocks(); ++s) {
    const int i = upperRow(s), j = upperColumn(s);
    out.block<3, 3>(3 * i, 3 * j) = upper(s);
    out.block<3, 3>(3 * j, 3 * i) = upper(s).transpose();
  }
  return out;
}

}  // namespace a3
