#pragma once
// The recent past of one particle: the positions a trail is drawn through.

#include <Eigen/Core>
#include <deque>
#include <vector>

namespace a3::app {

class Trail {
 public:
  /// Keeps at most `capacity` positions, each at least `spacing` (length) from the one before,
  /// so that a slow particle does not fill the trail with one point.
  explicit Trail(std::size_t capacity = 3000, double spacing = 1e-3);

  void record(const Eigen::Vector3d& p);
  void clear();
  /// Oldest first.
  const std::vector<Eigen::Vector3d>& points();
  bool empty() const { return samples_.empty(); }

 private:
  std::size_t capacity_;
  double spacing_;
  std::deque<Eigen::Vector3d> samples_;
  std::vector<Eigen::Vector3d> flat_;
  bool dirty_ = false;
};

/// The particle a trail follows unless the user picks one: the simple system's only particle,
/// the pendulum's bob, the chain's last link, a cloth's free corner (the last grid point).
int defaultTrailParticle(int particleCount);

}  // namespace a3::app
