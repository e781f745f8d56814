#include "a3/swing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "linalg/unit_vector.h"

namespace a3 {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kForever = std::numeric_limits<double>::infinity();
}  // namespace

Swing::Swing(const Eigen::Vector3d& axis, double amplitude, double period)
    : axis_(unitVector(axis)), amplitude_(amplitude), period_(period), t0_(0), t1_(0) {}

Swing::Swing(const SwingParams& p) : Swing(p.axis, p.amplitude, p.period) {
  scheduledStart_ = p.start;
  scheduledStop_ = p.stop;
  clear();
}

void Swing::start(double t) {
  if (activeAt(t)) {
    t1_ = kForever;  // cancel a pending stop
    return;
  }
  started_ = true;
  t0_ = t;
  t1_ = kForever;
}

void Swing::requestStop(double t) {
  if (!activeAt(t)) return;
  const double periods = std::ceil((t - t0_) / period_);
  t1_ = t0_ + std::max(1.0, periods) * period_;
}

void Swing::toggle(double t) {
  if (activeAt(t) && t1_ == kForever)
    requestStop(t);
  else
    start(t);
}

bool Swing::activeAt(double t) const { return started_ && t >= t0_ && t < t1_; }

void Swing::clear() {
  started_ = false;
  t0_ = t1_ = 0.0;
  if (scheduledStart_ == SwingParams::kNever) return;
  start(scheduledStart_);
  if (scheduledStop_ != SwingParams::kNever) requestStop(scheduledStop_);
}

PinOffset Swing::at(double t) const {
  PinOffset o;
  if (!activeAt(t)) return o;
  // d = A (1 - cos ωτ) / 2, d' = A ω sin(ωτ) / 2, d'' = A ω² cos(ωτ) / 2
  const double w = kTwoPi / period_;
  const double tau = t - t0_;
  const double half = 0.5 * amplitude_;
  o.d = half * (1.0 - std::cos(w * tau)) * axis_;
  o.v = half * w * std::sin(w * tau) * axis_;
  o.a = half * w * w * std::cos(w * tau) * axis_;
  return o;
}

}  // namespace a3
