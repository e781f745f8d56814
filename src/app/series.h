#pragma once
// A quantity over the last seconds of simulated time (the energy plot's curves).

#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace a3::app {

class Series {
 public:
  /// Keeps the samples of the last `seconds`, at most one per seconds / 600.
  explicit Series(double seconds = 10.0) : seconds_(seconds) {}

  void record(double t, double value);
  void clear() { samples_.clear(); }
  const std::deque<std::pair<double, double>>& samples() const { return samples_; }
  double seconds() const { return seconds_; }

 private:
  double seconds_;
  std::deque<std::pair<double, double>> samples_;  ///< (t, value), oldest first
};

}  // namespace a3::app
