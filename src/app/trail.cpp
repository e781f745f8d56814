#include "trail.h"

namespace a3::app {

Trail::Trail(std::size_t capacity, double spacing) : capacity_(capacity), spacing_(spacing) {}

void Trail::record(const Eigen::Vector3d& p) {
  if (!samples_.empty() && (p - samples_.back()).norm() < spacing_) return;
  samples_.push_back(p);
  while (samples_.size() > capacity_) samples_.pop_front();
  dirty_ = true;
}

void Trail::clear() {
  samples_.clear();
  flat_.clear();
  dirty_ = false;
}

const std::vector<Eigen::Vector3d>& Trail::points() {
  if (dirty_) {
    flat_.assign(samples_.begin(), samples_.end());
    dirty_ = false;
  }
  return flat_;
}

int defaultTrailParticle(int particleCount) { return particleCount > 0 ? particleCount - 1 : 0; }

}  // namespace a3::app
