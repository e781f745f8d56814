#include "series.h"

#include <cmath>

namespace a3::app {

void Series::record(double t, double value) {
  if (!std::isfinite(value)) return;
  // Time went back (a reset): the old curve belongs to another run.
  if (!samples_.empty() && t < samples_.back().first) samples_.clear();
  if (!samples_.empty() && t - samples_.back().first < seconds_ / 600.0) return;
  samples_.emplace_back(t, value);
  while (!samples_.empty() && samples_.front().first < t - seconds_) samples_.pop_front();
}

}  // namespace a3::app
