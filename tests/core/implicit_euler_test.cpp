// Implicit Euler's contract beyond the oscillator: refusal of first-order systems, pattern
// rebuilt when effects change, iterations reported.

#include "a3/implicit_euler.h"
#include "a3/pendulum_system.h"

#include <gtest/gtest.h>

#include <string>

#include "a3/cloth_system.h"
#include "a3/simple_system.h"
#include "a3/stepper_registry.h"
#include "a3/viscous_drag.h"

namespace a3 {
namespace {

TEST(MechanicalSteppers, RefuseAFirstOrderSystemNamingStepperAndSystem) {
  for (char letter : {'i', 'v'}) {
    SimpleSystem sys;
    auto stepper = findStepper(letter)->make();
    try {
      stepper->takeStep(sys, 0.1);
      ADD_FAILURE() << letter << " accepted SimpleSystem";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string(stepper->name())), std::string::npos) << what;
      EXPECT_NE(what.find("'simple'"), std::string::npos) << what;
    }
  }
}

TEST(ImplicitEuler, ReportsIterationsAndRebuildsWhenEffectsChange) {
  ClothParams p;
  p.n = 6;
  ClothSystem a(p), b(p);
  ImplicitEuler ia, ib;
  for (int k = 0; k < 10; ++k) {
    ia.takeStep(a, 0.02);
    ib.takeStep(b, 0.02);
  }
  EXPECT_GT(ia.lastStep().linearIterations, 0);
  EXPECT_TRUE(ia.lastStep().converged);
  // Remove the drag from a: the stepper must notice (structureVersion) and follow a fresh one.
  ASSERT_TRUE(a.removeEffect(a.find<ViscousDrag>()));
  ASSERT_TRUE(b.removeEffect(b.find<ViscousDrag>()));
  ImplicitEuler fresh;
  for (int k = 0; k < 10; ++k) {
    ia.takeStep(a, 0.02);
    fresh.takeStep(b, 0.02);
  }
  EXPECT_LT((a.state() - b.state()).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(ImplicitEuler, NonConvergenceIsReportedNotHidden) {
  ClothSystem cloth;
  ImplicitEuler ie;
  for (int k = 0; k < 5; ++k) ie.takeStep(cloth, 0.05);  // moving and bent: a real solve
  ASSERT_GT(ie.lastStep().linearIterations, 2);
  ie.setMaxIterations(2);
  ie.takeStep(cloth, 0.05);
  EXPECT_FALSE(ie.lastStep().converged);
  EXPECT_EQ(ie.lastStep().linearIterations, 2);
  EXPECT_NE(ie.lastStep().message.find("conjugate gradients stopped after 2 iterations"),
            std::string::npos)
      << ie.lastStep().message;
}

TEST(ImplicitEuler, PendulumComesToRestWhereStaticsSays) {
  PendulumParams p;
  p.drag = 2.0;
  PendulumSystem sys(p);
  ImplicitEuler ie;
  for (int k = 0; k < 1200; ++k) {  // 60 s at h = 0.05
    ie.takeStep(sys, 0.05);
    sys.projectState();
  }
  // At rest the spring holds the weight: k (|d| - r) = m g, straight below the anchor.
  const Eigen::Vector3d expected =
      p.anchor - Eigen::Vector3d(0, p.restLength + p.mass * p.gravity / p.stiffness, 0);
  EXPECT_LT((positions(sys.state()).col(1) - expected).norm(), 1e-9);
  EXPECT_LT(velocities(sys.state()).col(1).norm(), 1e-9);
}

}  // namespace
}  // namespace a3
