// The swing: a smooth prescribed motion that starts and ends at rest.

#include "a3/swing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

TEST(Swing, VelocityAndAccelerationAreDerivativesOfTheOffset) {
  Swing s(Eigen::Vector3d::UnitZ(), 0.6, 2.0);
  s.start(1.0);
  const double e = 1e-6;
  for (double t : {1.1, 1.7, 2.5, 3.9}) {
    const PinOffset o = s.at(t);
    EXPECT_NEAR(o.v.z(), (s.at(t + e).d.z() - s.at(t - e).d.z()) / (2 * e), 1e-8);
    EXPECT_NEAR(o.a.z(), (s.at(t + e).v.z() - s.at(t - e).v.z()) / (2 * e), 1e-6);
  }
  EXPECT_EQ(s.at(0.5).d, Eigen::Vector3d::Zero());  // before the start
}

TEST(Swing, StopWaitsForTheEndOfThePeriodAndEndsAtRest) {
  Swing s(Eigen::Vector3d::UnitZ(), 0.6, 2.0);
  s.start(0.0);
  s.requestStop(2.7);  // mid-period: goes on until t = 4
  EXPECT_TRUE(s.activeAt(3.9));
  EXPECT_FALSE(s.activeAt(4.0));
  const PinOffset end = s.at(4.0 - 1e-9);
  EXPECT_LT(end.d.norm(), 1e-9);
  EXPECT_LT(end.v.norm(), 1e-8);
}

TEST(Swing, PinsFollowTheSwingExactly) {
  ClothParams p = ClothParams::classic();
  p.n = 6;
  auto cloth = std::make_unique<ClothSystem>(p);
  ClothSystem& c = *cloth;
  Simulation sim(std::move(cloth), findStepper('r')->make(), 0.005);
  c.swing().start(0.0);
  ASSERT_EQ(sim.advance(300), 300);
  const double t = c.time();
  for (int k = 0; k < static_cast<int>(c.pins().size()); ++k) {
    const int i = c.pins()[k].particle;
    EXPECT_LT((positions(c.state()).col(i) - c.pinPosition(k, t)).norm(), 1e-15);
    EXPECT_LT((velocities(c.state()).col(i) - c.pinMotion(t).v).norm(), 1e-15);
  }
  EXPECT_GT(c.pinMotion(t).d.norm(), 0.0);
}

}  // namespace
}  // namespace a3
