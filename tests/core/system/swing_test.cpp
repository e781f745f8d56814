// The swing: a smooth prescribed motion that starts and ends at rest.

#include "a3/swing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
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

TEST(Swing, AScheduleStartsAndStopsByItselfAndResetReturnsToIt) {
  SwingParams p;
  p.start = 1.0;
  p.stop = 3.5;  // in the second period: the motion ends at 1 + 2 T = 5
  Swing s(p);
  EXPECT_FALSE(s.activeAt(0.99));
  EXPECT_TRUE(s.activeAt(1.0));
  EXPECT_NEAR(s.at(2.0).d.z(), p.amplitude, 1e-15);  // half a period in: d = A
  EXPECT_TRUE(s.activeAt(4.99));
  EXPECT_FALSE(s.activeAt(5.0));
  s.toggle(0.0);  // the user's key, before the schedule's start: swings from 0, never stops
  EXPECT_TRUE(s.activeAt(10.0));
  s.clear();  // reset: the schedule again
  EXPECT_FALSE(s.activeAt(0.5));
  EXPECT_TRUE(s.activeAt(1.0));
  EXPECT_FALSE(s.activeAt(5.0));
}

TEST(Swing, AnAxisOfAnyScaleIsAUnitAxis) {
  for (const double scale : {1e-300, 1.0, 1e300}) {
    SwingParams p;
    p.axis = Eigen::Vector3d(0, 3, 4) * scale;
    p.start = 0.0;
    const PinOffset o = Swing(p).at(1.0);  // d = A along the axis
    EXPECT_NEAR(o.d.y(), 0.6 * p.amplitude, 1e-15) << scale;
    EXPECT_NEAR(o.d.z(), 0.8 * p.amplitude, 1e-15) << scale;
  }
}

TEST(Swing, AScenesScheduleMovesItsPinsWithoutAKey) {
  SceneSpec spec = findScene("cloth")->spec(SceneOptions{});
  spec.swing.start = 0.5;
  spec.swing.stop = 0.5;  // one period: 0.5 to 2.5
  Scene scene = buildScene(spec);
  auto& cloth = dynamic_cast<MechanicalSystem&>(*scene.system);
  Simulation sim(std::move(scene.system), findStepper('r')->make(), 0.01);
  ASSERT_EQ(sim.advance(150), 150);  // t = 1.5: half a period in
  const int pin = cloth.pins()[0].particle;
  EXPECT_NEAR(positions(cloth.state())(2, pin) - cloth.pins()[0].anchor.z(), 0.6, 1e-12);
  ASSERT_EQ(sim.advance(150), 150);  // t = 3: at rest again
  EXPECT_EQ(positions(cloth.state()).col(pin), cloth.pins()[0].anchor);
}

}  // namespace
}  // namespace a3
