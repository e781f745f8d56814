#include "a3/force_jacobian.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace a3 {

void ForceJacobian::beginPattern(int particles, JacobianForm form) {
  n_ = particles;
  form_ = form;
  v_ = nullptr;
  recording_ = true;
  recorded_.clear();
  for (int i = 0; i < n_; ++i) recorded_.push_back({i, i, false});
}

void ForceJacobian::endPattern() {
  std::sort(recorded_.begin(), recorded_.end());
  rowStart_.assign(n_ + 1, 0);
  col_.clear();
  dvSlot_.clear();
  int dvBlocks = 0;
  for (std::size_t r = 0; r < recorded_.size(); ++r) {
    const Record& rec = recorded_[r];
    const bool first = r == 0 || recorded_[r - 1].i != rec.i || recorded_[r - 1].j != rec.j;
    if (first) {
      ++rowStart_[rec.i + 1];
      col_.push_back(rec.j);
      dvSlot_.push_back(-1);
    }
    if (rec.dv && dvSlot_.back() < 0) dvSlot_.back() = dvBlocks++;
  }
  for (int i = 0; i < n_; ++i) rowStart_[i + 1] += rowStart_[i];
  diagonal_.resize(n_);
  for (int i = 0; i < n_; ++i) diagonal_[i] = find(i, i);
  mirror_.resize(col_.size());
  for (int i = 0; i < n_; ++i)
    for (int k = rowStart_[i]; k < rowStart_[i + 1]; ++k) mirror_[k] = find(col_[k], i);
  if (form_ == JacobianForm::kSeparate) {
    dx_.assign(col_.size(), Eigen::Matrix3d::Zero());
    dv_.assign(dvBlocks, Eigen::Matrix3d::Zero());
    half_.clear();
    sum_.clear();
    dxV_.resize(3, 0);
  } else {
    dx_.clear();
    dv_.clear();
    half_.assign(col_.size(), -1);
    int halves = 0;
    for (int i = 0; i < n_; ++i)
      for (int k = rowStart_[i]; k < rowStart_[i + 1]; ++k)
        if (col_[k] >= i) half_[k] = halves++;
    for (int i = 0; i < n_; ++i)
      for (int k = rowStart_[i]; k < rowStart_[i + 1]; ++k)
        if (col_[k] < i) half_[k] = half_[mirror_[k]];
    sum_.assign(halves, Eigen::Matrix3d::Zero());
    dxV_.setZero(3, n_);
  }
  recorded_.clear();
  recorded_.shrink_to_fit();
  recording_ = false;
}

void ForceJacobian::setZero() {
  for (auto& b : dx_) b.setZero();
  for (auto& b : dv_) b.setZero();
  for (auto& b : sum_) b.setZero();
  dxV_.setZero();
}

void ForceJacobian::setCombination(double alpha, double beta, ConstPoints v) {
  if (v.cols() != n_)
    throw std::invalid_argument("force Jacobian: velocities of " + std::to_string(v.cols()) +
                                " particles for a pattern of " + std::to_string(n_));
  alpha_ = alpha;
  beta_ = beta;
  v_ = v.data();
}

Eigen::Map<const Eigen::Vector3d> ForceJacobian::velocity(int j) const {
  if (!v_)
    throw std::logic_error("force Jacobian: the combined form is filled before setCombination");
  return Eigen::Map<const Eigen::Vector3d>(v_ + 3 * static_cast<std::size_t>(j));
}

const Eigen::Matrix3d& ForceJacobian::dv(int k) const {
  static const Eigen::Matrix3d zero = Eigen::Matrix3d::Zero();
  return dvSlot_[k] >= 0 ? dv_[dvSlot_[k]] : zero;
}

int ForceJacobian::find(int i, int j) const {
  if (i < 0 || i >= n_) return -1;
  const auto first = col_.begin() + rowStart_[i], last = col_.begin() + rowStart_[i + 1];
  const auto it = std::lower_bound(first, last, j);
  return it != last && *it == j ? static_cast<int>(it - col_.begin()) : -1;
}

int ForceJacobian::slot(int i, int j) const {
  const int k = i == j && i >= 0 && i < n_ ? diagonal_[i] : find(i, j);
  if (k < 0)
    throw std::logic_error("force Jacobian block (" + std::to_string(i) + ", " + std::to_string(j) +
                           ") is not in the recorded pattern");
  return k;
}

void ForceJacobian::addDx(int i, int j, const Eigen::Matrix3d& K) {
  if (recording_) {
    recorded_.push_back({i, j, false});
    return;
  }
  if (form_ == JacobianForm::kSeparate) {
    dx_[slot(i, j)] += K;
    return;
  }
  const int k = slot(i, j);
  dxV_.col(i).noalias() += K * velocity(j);
  if (j >= i) sum_[half_[k]].noalias() += alpha_ * K;
}

void ForceJacobian::addDv(int i, int j, const Eigen::Matrix3d& D) {
  if (recording_) {
    recorded_.push_back({i, j, true});
    return;
  }
  const int k = slot(i, j);
  if (dvSlot_[k] < 0)
    throw std::logic_error("force Jacobian block (" + std::to_string(i) + ", " + std::to_string(j) +
                           ") has no recorded velocity part");
  if (form_ == JacobianForm::kSeparate)
    dv_[dvSlot_[k]] += D;
  else if (j >= i)
    sum_[half_[k]].noalias() += beta_ * D;
}

void ForceJacobian::addPairDx(int i, int j, const Eigen::Matrix3d& K) {
  if (recording_) {
    recorded_.push_back({i, j, false});
    recorded_.push_back({j, i, false});
    return;
  }
  const int ij = slot(i, j);  // recorded with its mirror (j, i)
  const int ii = slot(i, i), jj = slot(j, j);
  if (form_ == JacobianForm::kCombined) {
    // F_i = g(x_i - x_j): (∂F/∂x v)_i = K (v_i - v_j) = -(∂F/∂x v)_j; S gets αK on both
    // diagonal blocks and -αK on the pair's block.
    const Eigen::Vector3d Kv = K * (velocity(i) - velocity(j));
    dxV_.col(i) += Kv;
    dxV_.col(j) -= Kv;
    const Eigen::Matrix3d S = alpha_ * K;
    sum_[half_[ii]] += S;
    sum_[half_[jj]] += S;
    sum_[half_[ij]] -= S;
    return;
  }
  dx_[ii] += K;
  dx_[jj] += K;
  dx_[ij] -= K;
  dx_[mirror_[ij] >= 0 ? mirror_[ij] : slot(j, i)] -= K;
}

void ForceJacobian::addPairDv(int i, int j, const Eigen::Matrix3d& D) {
  if (recording_) {
    for (const auto& [a, b] : {std::pair{i, i}, std::pair{j, j}, std::pair{i, j}, std::pair{j, i}})
      recorded_.push_back({a, b, true});
    return;
  }
  const int ij = slot(i, j);  // recorded with its mirror (j, i)
  const int ji = mirror_[ij] >= 0 ? mirror_[ij] : slot(j, i);
  for (const int k : {diagonal_[i], diagonal_[j], ij, ji})
    if (dvSlot_[k] < 0)
      throw std::logic_error("force Jacobian block (" + std::to_string(i) + ", " +
                             std::to_string(j) + ") has no recorded velocity part");
  if (form_ == JacobianForm::kCombined) {
    const Eigen::Matrix3d S = beta_ * D;
    sum_[half_[diagonal_[i]]] += S;
    sum_[half_[diagonal_[j]]] += S;
    sum_[half_[ij]] -= S;
    return;
  }
  dv_[dvSlot_[diagonal_[i]]] += D;
  dv_[dvSlot_[diagonal_[j]]] += D;
  dv_[dvSlot_[ij]] -= D;
  dv_[dvSlot_[ji]] -= D;
}

void ForceJacobian::addPairInRows(int i, int j, const Eigen::Matrix3d& K, const Eigen::Matrix3d* D,
                                  int begin, int end) {
  const bool ownsI = i >= begin && i < end, ownsJ = j >= begin && j < end;
  const bool ownsPair = i < j ? ownsI : ownsJ;  // the block (min, max) is row min's
  const int ii = diagonal_[i], jj = diagonal_[j];
  const int ij = ownsPair ? find(i, j) : -1;
  if (D) {
    const Eigen::Matrix3d S = beta_ * *D;
    if (ownsI) sum_[half_[ii]] += S;
    if (ownsJ) sum_[half_[jj]] += S;
    if (ownsPair) sum_[half_[ij]] -= S;
  }
  const Eigen::Map<const Eigen::Vector3d> vi(v_ + 3 * static_cast<std::size_t>(i));
  const Eigen::Map<const Eigen::Vector3d> vj(v_ + 3 * static_cast<std::size_t>(j));
  const Eigen::Vector3d Kv = K * (vi - vj);
  if (ownsI) dxV_.col(i) += Kv;
  if (ownsJ) dxV_.col(j) -= Kv;
  const Eigen::Matrix3d S = alpha_ * K;
  if (ownsI) sum_[half_[ii]] += S;
  if (ownsJ) sum_[half_[jj]] += S;
  if (ownsPair) sum_[half_[ij]] -= S;
}

void ForceJacobian::addSymmetric(int i, int j, const Eigen::Matrix3d& K, const Eigen::Matrix3d* D) {
  if (recording_) {
    recorded_.push_back({i, j, D != nullptr});
    if (i != j) recorded_.push_back({j, i, D != nullptr});
    return;
  }
  const int ij = slot(i, j);
  const int ji = i == j ? ij : mirror_[ij] >= 0 ? mirror_[ij] : slot(j, i);
  if (D && (dvSlot_[ij] < 0 || dvSlot_[ji] < 0))
    throw std::logic_error("force Jacobian block (" + std::to_string(i) + ", " + std::to_string(j) +
                           ") has no recorded velocity part");
  if (form_ == JacobianForm::kCombined) {
    // (∂F/∂x v)_i += K v_j, (∂F/∂x v)_j += Kᵀ v_i; S_ij = α K + β D, kept above the diagonal.
    dxV_.col(i).noalias() += K * velocity(j);
    if (i != j) dxV_.col(j).noalias() += K.transpose() * velocity(i);
    Eigen::Matrix3d S = alpha_ * K;
    if (D) S += beta_ * *D;
    if (j >= i)
      sum_[half_[ij]] += S;
    else
      sum_[half_[ij]] += S.transpose();
    return;
  }
  dx_[ij] += K;
  if (i != j) dx_[ji] += K.transpose();
  if (!D) return;
  dv_[dvSlot_[ij]] += *D;
  if (i != j) dv_[dvSlot_[ji]] += D->transpose();
}

}  // namespace a3
