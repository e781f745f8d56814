// Provot's strain limit with its exact stage (the cloth-provot scene): after every step of a 20 s
// swinging run of the default cloth no limited spring is stretched beyond the limit by more than
// round-off, the pins stay on their prescribed path, and every solver that runs the plain soft
// cloth at a step runs it at that step with the limit too.

#include "a3/strain_limit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "a3/cloth_system.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"

namespace a3 {
namespace {

struct Run {
  char solver;
  double h;
};

// The cloth falls, hangs, and swings from 2 s to the end.
constexpr double kSwingFrom = 2.0, kUntil = 20.0;

class StrainLimitRun : public ::testing::TestWithParam<Run> {};

TEST_P(StrainLimitRun, NoSpringBeyondTheLimitAfterAnyStepOfASwing) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "20 s at small steps, twice: optimized, unsanitized builds";
#endif
  const auto [solver, h] = GetParam();
  const long steps = std::lround(kUntil / h);
  // The plain soft cloth (no limit) holds at this step: it is a step where the limit must.
  {
    ClothParams plain;
    plain.strainLimit.reset();
    Simulation sim(std::make_unique<ClothSystem>(plain), findStepper(solver)->make(), h);
    auto& cloth = static_cast<ClothSystem&>(sim.system());
    for (long k = 0; k < steps; ++k) {
      if (k == std::lround(kSwingFrom / h)) cloth.swing().toggle(cloth.time());
      ASSERT_TRUE(sim.step()) << "the plain cloth: " << *sim.divergence();
    }
  }
  ClothParams provot;  // the cloth-provot scene: the default cloth, its limit held exactly
  provot.strainLimit->exact = true;
  provot.strainLimit->tethers = false;
  provot.strainLimit->chebyshev = 0.0;
  Simulation sim(std::make_unique<ClothSystem>(provot), findStepper(solver)->make(), h);
  auto& cloth = static_cast<ClothSystem&>(sim.system());
  const StrainLimit* limit = cloth.findConstraint<StrainLimit>();
  ASSERT_NE(limit, nullptr);
  const double max = limit->params().max;
  double worst = 0.0, worstPin = 0.0;
  int newton = 0, held = 0;
  for (long k = 0; k < steps; ++k) {
    if (k == std::lround(kSwingFrom / h)) cloth.swing().toggle(cloth.time());
    ASSERT_TRUE(sim.step()) << *sim.divergence();
    const ConstPoints x = positions(cloth.state());
    // Round-off of a length: the exact stage stops at 1e-13 of the limit.
    worst = std::max(worst, limit->maxStrain(x) - max);
    ASSERT_LE(limit->maxStrain(x), max + 1e-12) << "step " << k + 1 << ", t " << cloth.time();
    for (int p = 0; p < static_cast<int>(cloth.pins().size()); ++p)
      worstPin =
          std::max(worstPin, (x.col(cloth.pins()[p].particle) - cloth.pinPosition(p, cloth.time()))
                                 .lpNorm<Eigen::Infinity>());
    newton = std::max(newton, StrainLimit::lastStats().newtonIterations);
    held = std::max(held, StrainLimit::lastStats().held);
  }
  EXPECT_LE(worstPin, 1e-15);
  EXPECT_TRUE(cloth.state().allFinite());
  std::printf(
      "%c h = %g: worst strain beyond the limit %.2e, pins off their path %.1e, "
      "Gauss-Newton corrections at most %d, springs held at most %d\n",
      solver, h, worst, worstPin, newton, held);
}

INSTANTIATE_TEST_SUITE_P(ExplicitSolvers, StrainLimitRun,
                         ::testing::Values(Run{'e', 0.002}, Run{'t', 0.005}, Run{'r', 0.01},
                                           Run{'v', 0.01}),
                         [](const auto& info) { return std::string(1, info.param.solver); });

}  // namespace
}  // namespace a3
