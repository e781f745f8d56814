#include "a3/force_jacobian.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace a3 {

void ForceJacobian::beginPattern(int particles) {
  n_ = particles;
  recording_ = true;
  recorded_.clear();
  for (int i = 0; i < n_; ++i) recorded_.emplace_back(i, i);
}

void ForceJacobian::endPattern() {
  std::sort(recorded_.begin(), recorded_.end());
  recorded_.erase(std::unique(recorded_.begin(), recorded_.end()), recorded_.end());
  rowStart_.assign(n_ + 1, 0);
  col_.resize(recorded_.size());
  for (std::size_t k = 0; k < recorded_.size(); ++k) {
    ++rowStart_[recorded_[k].first + 1];
    col_[k] = recorded_[k].second;
  }
  for (int i = 0; i < n_; ++i) rowStart_[i + 1] += rowStart_[i];
  dx_.assign(col_.size(), Eigen::Matrix3d::Zero());
  dv_.assign(col_.size(), Eigen::Matrix3d::Zero());
  recorded_.clear();
  recorded_.shrink_to_fit();
  recording_ = false;
}

void ForceJacobian::setZero() {
  for (auto& b : dx_) b.setZero();
  for (auto& b : dv_) b.setZero();
}

int ForceJacobian::find(int i, int j) const {
  if (i < 0 || i >= n_) return -1;
  const auto first = col_.begin() + rowStart_[i], last = col_.begin() + rowStart_[i + 1];
  const auto it = std::lower_bound(first, last, j);
  return it != last && *it == j ? static_cast<int>(it - col_.begin()) : -1;
}

int ForceJacobian::slot(int i, int j) const {
  const int k = find(i, j);
  if (k < 0)
    throw std::logic_error("force Jacobian block (" + std::to_string(i) + ", " + std::to_string(j) +
                           ") is not in the recorded pattern");
  return k;
}

void ForceJacobian::addDx(int i, int j, const Eigen::Matrix3d& K) {
  if (recording_) {
    recorded_.emplace_back(i, j);
    return;
  }
  dx_[slot(i, j)] += K;
}

void ForceJacobian::addDv(int i, int j, const Eigen::Matrix3d& D) {
  if (recording_) {
    recorded_.emplace_back(i, j);
    return;
  }
  dv_[slot(i, j)] += D;
}

void ForceJacobian::addPairDx(int i, int j, const Eigen::Matrix3d& K) {
  if (recording_) {
    recorded_.emplace_back(i, j);
    recorded_.emplace_back(j, i);
    return;
  }
  dx_[slot(i, i)] += K;
  dx_[slot(j, j)] += K;
  dx_[slot(i, j)] -= K;
  dx_[slot(j, i)] -= K;
}

}  // namespace a3
