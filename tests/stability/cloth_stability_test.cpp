// Stability on the cloth: stiff springs at a frame-sized step, huge steps, degenerate
// geometry, mirror symmetry.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "hard_cases.h"
#include "steppers/implicit_euler.h"

namespace a3 {
namespace {

using testing::maxStrain;
using testing::stiffClothParams;

constexpr double kFrame = 1.0 / 30;

TEST(StiffCloth, ImplicitEulerStaysFiniteLosesEnergyAndBarelyStretches) {
  auto owned = std::make_unique<ClothSystem>(stiffClothParams());
  ClothSystem& cloth = *owned;
  Simulation sim(std::move(owned), findStepper('i')->make(), kFrame);
  const double e0 = cloth.energy(cloth.state(), 0);
  const long steps = std::lround(20.0 / kFrame);
  double worstStrain = 0, highestEnergy = e0;
  int minIt = 1 << 30, maxIt = 0;
  long sumIt = 0;
  for (long k = 0; k < steps; ++k) {
    ASSERT_TRUE(sim.step()) << sim.divergence().value_or("");
    ASSERT_FALSE(sim.warning()) << *sim.warning();
    ASSERT_TRUE(cloth.state().allFinite());
    // The pins never move here, so no work is done on the cloth: E may only fall.
    highestEnergy = std::max(highestEnergy, cloth.energy(cloth.state(), cloth.time()));
    worstStrain = std::max(worstStrain, maxStrain(cloth, cloth.state()));
    const int it = sim.stepper().lastStep().linearIterations;
    minIt = std::min(minIt, it);
    maxIt = std::max(maxIt, it);
    sumIt += it;
  }
  // Round-off of E: a sum of ~10³ terms of size up to |e0|.
  EXPECT_LE(highestEnergy, e0 + 1e-12 * std::abs(e0));
  EXPECT_LE(worstStrain, 0.10);
  std::printf(
      "stiff cloth, implicit Euler h = 1/30: CG iterations min %d mean %.1f max %d; "
      "max strain %.4f; E %.6g -> %.6g\n",
      minIt, double(sumIt) / steps, maxIt, worstStrain, e0,
      cloth.energy(cloth.state(), cloth.time()));
}

class StiffClothExplicit : public ::testing::TestWithParam<char> {};

TEST_P(StiffClothExplicit, IsReportedAsDivergedNotAsNaNs) {
  auto owned = std::make_unique<ClothSystem>(stiffClothParams());
  ClothSystem& cloth = *owned;
  Simulation sim(std::move(owned), findStepper(GetParam())->make(), kFrame);
  const long steps = std::lround(20.0 / kFrame);
  const long taken = sim.advance(steps);
  EXPECT_LT(taken, steps);
  ASSERT_TRUE(sim.divergence());
  EXPECT_NE(sim.divergence()->find("diverged at step " + std::to_string(taken + 1)),
            std::string::npos)
      << *sim.divergence();
  EXPECT_NE(sim.divergence()->find("smaller step"), std::string::npos);
  EXPECT_TRUE(cloth.state().allFinite());  // the last sane state is kept
}

INSTANTIATE_TEST_SUITE_P(EulerAndTrapezoidal, StiffClothExplicit, ::testing::Values('e', 't'),
                         [](const auto& info) { return std::string(1, info.param); });

TEST(ExtremeSteps, ImplicitEulerOnTheDefaultClothStaysFinite) {
  for (double h : {0.5, 1.0}) {
    auto owned = std::make_unique<ClothSystem>();
    ClothSystem& cloth = *owned;
    Simulation sim(std::move(owned), findStepper('i')->make(), h);
    const long steps = std::lround(50.0 / h);
    ASSERT_EQ(sim.advance(steps), steps) << "h = " << h << ": " << *sim.divergence();
    EXPECT_FALSE(sim.warning()) << "h = " << h << ": " << *sim.warning();
    EXPECT_TRUE(cloth.state().allFinite());
    // It hangs below its pins (y = 1) and not absurdly far: the springs hold.
    const ConstPoints x = positions(cloth.state());
    EXPECT_LT(x.row(1).maxCoeff(), 1.0 + 1e-9) << "h = " << h;
    EXPECT_GT(x.row(1).minCoeff(), -5.0) << "h = " << h;
  }
}

// Every stepper at its registered default step (the one it is stable at on the default cloth).
class EveryStepper : public ::testing::TestWithParam<char> {};

std::vector<char> allLetters() {
  std::vector<char> out;
  for (const StepperInfo& s : steppers()) out.push_back(s.letter);
  return out;
}

void runFinite(std::unique_ptr<ClothSystem> owned, char letter, double T) {
  ClothSystem& cloth = *owned;
  const double h = findStepper(letter)->defaultStep;
  Simulation sim(std::move(owned), findStepper(letter)->make(), h);
  const long steps = std::lround(T / h);
  ASSERT_EQ(sim.advance(steps), steps) << *sim.divergence();
  EXPECT_TRUE(cloth.state().allFinite());
  EXPECT_LT(cloth.state().cwiseAbs().maxCoeff(), 100.0);
}

TEST_P(EveryStepper, ClothOfZeroSizeAllAtOnePointStaysFinite) {
  // width 0: every particle at one point and every spring of zero length and zero rest length.
  ClothParams p;
  p.width = 0.0;
  runFinite(std::make_unique<ClothSystem>(p), GetParam(), 1.0);
}

TEST_P(EveryStepper, ClothCollapsedToOnePointStaysFinite) {
  // The default cloth (springs of positive rest length) with every free particle moved onto
  // one point: springs of zero length, whose direction is undefined.
  auto cloth = std::make_unique<ClothSystem>();
  State X = cloth->state();
  Points x = positions(X);
  for (int i = 0; i < cloth->particleCount(); ++i)
    if (cloth->inverseMasses()[i] != 0.0) x.col(i) = Eigen::Vector3d(0, 0.5, 1);
  cloth->setState(X, 0.0);
  runFinite(std::move(cloth), GetParam(), 1.0);
}

// The first cloth with the default cloth's dampers: symmetric forces keep a symmetric cloth
// symmetric to round-off. (The default cloth's strain limit does not: its velocity correction
// v += Δx / h divides what a projection leaves unconverged by h, and at the smallest default
// steps, 1e-4 and 0.002, that amplifies round-off to 1e-4 within 5 s; see the closing note.)
TEST_P(EveryStepper, DampedClothStaysMirrorSymmetric) {
  const char letter = GetParam();
  if (letter == 'x')
    GTEST_SKIP() << "x sweeps its rows in an order that is not symmetric: its asymmetry halves "
                    "with the substep (SmallSteps.MirrorAsymmetryHalvesWithTheSubstep)";
  ClothParams p = ClothParams::classic();
  p.damping = ClothParams{}.damping;
  auto owned = std::make_unique<ClothSystem>(p);
  ClothSystem& cloth = *owned;
  const double h = findStepper(letter)->defaultStep;
  Simulation sim(std::move(owned), findStepper(letter)->make(), h);
  const long steps = std::lround(5.0 / h);
  ASSERT_EQ(sim.advance(steps), steps) << *sim.divergence();
  // Mirror j ↔ n-1-j about the plane x = cx through the pins' midpoint.
  const ConstPoints x = positions(cloth.state());
  const int n = cloth.n();
  const double cx = cloth.params().origin.x() + 0.5 * cloth.params().width;
  const double tol = 1e-9 * cloth.params().width;
  double worst = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d a = x.col(cloth.indexOf(i, j));
      const Eigen::Vector3d b = x.col(cloth.indexOf(i, n - 1 - j));
      worst = std::max({worst, std::abs((a.x() - cx) + (b.x() - cx)), std::abs(a.y() - b.y()),
                        std::abs(a.z() - b.z())});
    }
  EXPECT_LE(worst, tol);
  // ... and it did move: the bottom row fell.
  EXPECT_LT(x(1, cloth.indexOf(n - 1, n / 2)), 0.5);
}

INSTANTIATE_TEST_SUITE_P(AtTheirDefaultSteps, EveryStepper, ::testing::ValuesIn(allLetters()),
                         [](const auto& info) { return std::string(1, info.param); });

}  // namespace
}  // namespace a3
