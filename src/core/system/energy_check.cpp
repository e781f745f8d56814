#include "system/energy_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "a3/mechanical_system.h"
#include "forces/gravity.h"

namespace a3 {

void EnergyCheck::start(const MechanicalSystem& s) {
  const State& X = s.state();
  const ConstPoints x = positions(X);
  const double t = s.time();
  e0_ = s.energy(X, t);
  work_ = 0.0;
  largest_ = 0.0;
  above_ = false;
  since_ = t;
  scratch_.resize(3, x.cols());
  double mass = 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    if (s.inverseMasses()[i] == 0.0) continue;
    mass += s.masses()[i];
    lo = lo.cwiseMin(x.col(i));
    hi = hi.cwiseMax(x.col(i));
  }
  free_ = mass > 0.0;
  const double extent = free_ ? (hi - lo).norm() : 0.0;
  const Gravity* gravity = s.find<Gravity>();
  const double g = gravity ? gravity->acceleration().norm() : 0.0;
  const double ug = gravity ? gravity->potentialEnergy(x, t) : 0.0;
  // S = max(M |g| (L + 1) + |E(0) - U_g(0)|, M · 1 m²/s²)
  scale_ = std::max(mass * g * (extent + 1.0) + std::abs(e0_ - ug), mass * 1.0);
}

std::optional<std::string> EnergyCheck::afterStep(const MechanicalSystem& s) {
  // The 1e-9 s: a grid of steps that should meet kInterval exactly is not put off by round-off.
  if (!free_ || s.time() - since_ < kInterval - 1e-9) return std::nullopt;
  const State& X = s.state();
  const ConstPoints x = positions(X);
  const double t = s.time();
  const double u = s.potentialEnergy(x, t);
  // The pins' work since the last check: U(x, pins now) - U(x, pins where they were), where
  // they moved (the swing).
  bool moved = false;
  for (int k = 0; k < static_cast<int>(s.pins().size()) && !moved; ++k)
    moved = s.pinPosition(k, since_) != x.col(s.pins()[k].particle);
  if (moved) {
    scratch_ = x;
    for (int k = 0; k < static_cast<int>(s.pins().size()); ++k)
      scratch_.col(s.pins()[k].particle) = s.pinPosition(k, since_);
    work_ += u - s.potentialEnergy(ConstPoints(scratch_.data(), 3, scratch_.cols()), t);
  }
  // The forces' work: at most their power bound over the interval.
  for (const auto& effect : s.effects()) work_ += (t - since_) * effect->powerBound(x, t);
  since_ = t;
  const double e = s.kineticEnergy(X) + u;  // MechanicalSystem::energy, U computed once
  const double supplied = std::max(work_, 0.0);
  const double excess = (e - e0_ - supplied) / scale_;
  largest_ = std::max(largest_, excess);
  // Only an excess that lasts kPersist counts: a projection's one-time correction is over
  // sooner.
  if (!(excess > kSlack)) {
    above_ = false;
    return std::nullopt;
  }
  if (!above_) {
    above_ = true;
    aboveSince_ = t;
  }
  if (t - aboveSince_ < kPersist) return std::nullopt;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "the energy has been beyond what its start, its pins and its wind can have "
                "given it for %.3g s: %.3g J against at most %.3g J (%.3g J at the start, %.3g "
                "J of work, and %g times the scene's scale of %.3g J for the solver's error)",
                t - aboveSince_, e, e0_ + supplied + kSlack * scale_, e0_, supplied, kSlack,
                scale_);
  return std::string(buf);
}

}  // namespace a3
