// With drag the pendulum and the chain come to rest where statics says.

#include <gtest/gtest.h>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "systems/chain_system.h"
#include "systems/pendulum_system.h"

namespace a3 {
namespace {

void runUntilRest(ParticleSystem& sys, double h, double T) {
  auto rk4 = findStepper('r')->make();
  const long n = std::lround(T / h);
  for (long k = 0; k < n; ++k) {
    rk4->takeStep(sys, h);
    sys.projectState();
  }
}

TEST(Statics, PendulumStretchIsWeightOverStiffness) {
  PendulumParams p;
  p.drag = 2.0;  // amplitude decays like exp(-drag t / 2m): 1e-9 after ~20 s
  PendulumSystem sys(p);
  runUntilRest(sys, 0.01, 30.0);
  const ConstPoints x = positions(sys.state());
  const Eigen::Vector3d bob = x.col(1);
  // At rest the spring holds the weight: k (|d| - r) = m g, straight below the anchor.
  const Eigen::Vector3d expected =
      p.anchor - Eigen::Vector3d(0, p.restLength + p.mass * p.gravity / p.stiffness, 0);
  EXPECT_LT((bob - expected).norm(), 1e-6);
  EXPECT_LT(velocities(sys.state()).norm(), 1e-6);
}

TEST(Statics, ChainSpringsCarryTheWeightBelowThem) {
  ChainParams p;
  p.drag = 2.0;
  ChainSystem sys(p);
  runUntilRest(sys, 0.005, 60.0);
  const ConstPoints x = positions(sys.state());
  double y = p.anchor.y();
  for (int s = 0; s + 1 < p.particles; ++s) {
    // Spring s holds the particles s+1 … N-1: stretch = (N-1-s) m g / k.
    const double stretch = (p.particles - 1 - s) * p.mass * p.gravity / p.stiffness;
    y -= p.restLength + stretch;
    EXPECT_NEAR((x.col(s + 1) - x.col(s)).norm(), p.restLength + stretch, 1e-6) << "spring " << s;
    EXPECT_NEAR(x(1, s + 1), y, 1e-6);
    EXPECT_NEAR(x(0, s + 1), p.anchor.x(), 1e-6);
  }
}

}  // namespace
}  // namespace a3
