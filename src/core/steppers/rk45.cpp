#include "steppers/rk45.h"

#include <algorithm>
#include <cmath>

namespace a3 {

namespace {
// The Dormand–Prince tableau: c_i, a_ij; b_i (order 5) = the last row of a; e_i = b_i - b*_i
// (b* the embedded order-4 weights).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                 b6 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;

constexpr double kSafety = 0.9;
constexpr double kMaxGrowth = 5.0;
constexpr double kMaxShrink = 0.2;
constexpr long kMaxSubsteps = 1000000;  // per takeStep
}  // namespace

// The trial X' = X + h Σ b_i k_i of a sub-step of size `step` from (y_, t), with the stages
// k2 … k7 (k7 = f at the fifth-order solution, the next k1).
void RK45::stages(ParticleSystem& system, double t, double step) {
  stage_ = y_ + (step * a21) * k1_;
  eval(system, stage_, t + c2 * step, k2_);
  stage_ = y_ + step * (a31 * k1_ + a32 * k2_);
  eval(system, stage_, t + c3 * step, k3_);
  stage_ = y_ + step * (a41 * k1_ + a42 * k2_ + a43 * k3_);
  eval(system, stage_, t + c4 * step, k4_);
  stage_ = y_ + step * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
  eval(system, stage_, t + c5 * step, k5_);
  stage_ = y_ + step * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
  eval(system, stage_, t + step, k6_);
  // X' = X + h (b1 k1 + b3 k3 + b4 k4 + b5 k5 + b6 k6)
  trial_ = y_ + step * (b1 * k1_ + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
  eval(system, trial_, t + step, k7_);
}

// err = RMS of h Σ e_i k_i scaled by atol + rtol max(|X|, |X'|) (HUGE_VAL if not finite).
double RK45::error(double step) const {
  const Eigen::Index n = y_.size();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double e =
        step * (e1 * k1_[i] + e3 * k3_[i] + e4 * k4_[i] + e5 * k5_[i] + e6 * k6_[i] + e7 * k7_[i]);
    const double scale = atol_ + rtol_ * std::max(std::abs(y_[i]), std::abs(trial_[i]));
    sum += (e / scale) * (e / scale);
  }
  double err = n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
  if (!std::isfinite(err)) err = HUGE_VAL;
  return err;
}

// X += remaining k1: the rest of the step in one unchecked sub-step, when the tolerance cannot
// be met.
void RK45::finishUnchecked(double step, double remaining) {
  stats_.converged = false;
  stats_.explain(
      "RK45: could not meet the tolerance (sub-step %.3g s after %.0f sub-steps); the rest "
      "of the step was taken unchecked",
      step, stats_.substeps);
  // Cover the rest with one unchecked sub-step so that the step still ends at tEnd.
  trial_ = y_ + remaining * k1_;
  y_ = trial_;
}

// The scratch sized, y_ = X and k1 = f(X, t) (unless the last call left it: FSAL).
void RK45::beginStep(ParticleSystem& system) {
  const Eigen::Index n = system.state().size();
  for (State* v : {&y_, &k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &stage_, &trial_}) fit(*v, n);
  const double t = system.time();
  y_ = system.state();
  stats_ = StepStats{};
  stats_.substeps = 0;
  // FSAL: the last stage of the previous call is f at the state it left, if still stored.
  if (!(fsalValid_ && fsalSystem_ == &system && fsalTime_ == t && fsalState_.size() == n &&
        fsalState_ == y_))
    eval(system, y_, t, k1_);
}

// The system at (y_, tEnd); the sub-step size hs and the FSAL stage kept for the next call.
void RK45::endStep(ParticleSystem& system, double tEnd, double hs) {
  hNext_ = hs;
  system.setState(y_, tEnd);
  fsalValid_ = stats_.converged;
  fsalSystem_ = &system;
  fsalTime_ = tEnd;
  fit(fsalState_, y_.size());
  fsalState_ = y_;
}

void RK45::takeStep(ParticleSystem& system, double h) {
  const double tEnd = system.time() + h;
  double t = system.time();
  beginStep(system);
  double hs = hNext_ > 0.0 ? hNext_ : h;
  bool rejectedLast = false;

  while (t < tEnd) {
    const double remaining = tEnd - t;
    // Finish exactly at tEnd; do not leave a sliver of a sub-step behind.
    const bool last = hs >= remaining * (1.0 - 1e-12);
    const double step = last ? remaining : hs;
    if (!(step > 1e-14 * std::max(1.0, std::abs(t))) || stats_.substeps >= kMaxSubsteps) {
      finishUnchecked(step, remaining);
      t = tEnd;
      break;
    }
    stages(system, t, step);
    const double err = error(step);
    // h' = h min(5, max(0.2, 0.9 err^(-1/5)))
    double factor = err > 0.0 ? kSafety * std::pow(err, -0.2) : kMaxGrowth;
    factor = std::clamp(factor, kMaxShrink, kMaxGrowth);
    if (err <= 1.0) {
      if (rejectedLast) factor = std::min(factor, 1.0);
      t = last ? tEnd : t + step;
      y_.swap(trial_);
      k1_.swap(k7_);
      ++stats_.substeps;
      rejectedLast = false;
      // A final sub-step cut short to land on tEnd does not shrink the remembered size.
      const double grown = step * factor;
      hs = (last && step < hs) ? std::max(grown, hs) : grown;
    } else {
      ++stats_.rejections;
      rejectedLast = true;
      hs = step * factor;
    }
  }
  endStep(system, tEnd, hs);
}

}  // namespace a3
