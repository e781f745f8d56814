// 100,000 implicit steps of the default cloth: it must come to rest at the statics solution.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "hard_cases.h"

namespace a3 {
namespace {

TEST(LongRun, HundredThousandImplicitStepsEndAtRestInEquilibrium) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  // About 20 s optimized; unoptimized and sanitized builds are ten to thirty times slower. The
  // same stepper code runs under the sanitizers in the shorter tests of this suite.
  GTEST_SKIP() << "the 100,000-step run is only part of optimized, unsanitized builds";
#endif
  // The first cloth: without a strain limit its rest is a balance of forces alone (the default
  // cloth's limit holds part of the weight by projection, which no force balance includes).
  auto owned = std::make_unique<ClothSystem>(ClothParams::classic());
  ClothSystem& cloth = *owned;
  const double h = findStepper('i')->defaultStep;
  Simulation sim(std::move(owned), findStepper('i')->make(), h);
  double worst = 0;
  for (long k = 0; k < 100000; ++k) {
    ASSERT_TRUE(sim.step()) << *sim.divergence();
    ASSERT_FALSE(sim.warning()) << *sim.warning();
    if (k % 100 == 0) worst = std::max(worst, cloth.state().cwiseAbs().maxCoeff());
  }
  ASSERT_TRUE(cloth.state().allFinite());
  EXPECT_LT(worst, 10.0);  // bounded: the cloth is 2 units wide and hangs from y = 1
  // Statics: at rest (v = 0) the net force F(x, 0) on every free particle vanishes.
  const State& X = cloth.state();
  Eigen::Matrix3Xd f(3, cloth.particleCount());
  Eigen::Matrix3Xd zero = Eigen::Matrix3Xd::Zero(3, cloth.particleCount());
  cloth.forces(positions(X), ConstPoints(zero.data(), 3, zero.cols()), cloth.time(),
               Points(f.data(), 3, f.cols()));
  double residual = 0, speed = 0;
  for (int i = 0; i < cloth.particleCount(); ++i) {
    if (cloth.inverseMasses()[i] == 0.0) continue;
    residual = std::max(residual, f.col(i).norm());
    speed = std::max(speed, velocities(X).col(i).norm());
  }
  // Each particle's weight is m g = 0.044 N; the springs' forces are of the same order.
  const double weight = cloth.params().mass * cloth.params().gravity;
  EXPECT_LT(residual, 1e-9 * weight);
  EXPECT_LT(speed, 1e-9);
  std::printf("after 100000 steps (t = %g s): max |F| = %.3g N (weight %.3g N), max |v| = %.3g\n",
              cloth.time(), residual, weight, speed);
}

}  // namespace
}  // namespace a3
