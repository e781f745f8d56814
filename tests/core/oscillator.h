#pragma once
// Test fixtures: a linear oscillator with a known solution.

#include <cmath>
#include <memory>

#include "a3/mechanical_system.h"
#include "forces/springs.h"

namespace a3::testing {

/// One particle of mass m on a spring of rest length 0 and stiffness k to a pinned anchor at the
/// origin; no gravity, no drag. ω = sqrt(k / m); E = ½ m v² + ½ k x².
inline std::unique_ptr<MechanicalSystem> makeOscillator(double k, double m, double x0 = 1.0,
                                                        double v0 = 0.0) {
  auto sys = std::make_unique<MechanicalSystem>("oscillator");
  const int anchor = sys->addParticle(Eigen::Vector3d::Zero(), m);
  const int bob = sys->addParticle(Eigen::Vector3d(x0, 0, 0), m, Eigen::Vector3d(v0, 0, 0));
  sys->pin(anchor);
  auto springs = std::make_unique<Springs>();
  springs->add(anchor, bob, 0.0, k, SpringKind::kOther);
  sys->addEffect(std::move(springs));
  sys->finalize();
  return sys;
}

}  // namespace a3::testing
