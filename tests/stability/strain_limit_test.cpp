// Provot's strain limit with its exact stage (the cloth-provot scene): after every step of a 20 s
// swinging run of the default cloth no limited spring is stretched beyond the limit by more than
// round-off, the pins stay on their prescribed path, and every solver that runs the plain soft
// cloth at a step runs it at that step with the limit too. And the default cloth's accelerated
// sweeps keep the hanging cloth as mirror-symmetric as its pins and its grid are.

#include "projections/strain_limit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "systems/cloth_system.h"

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
  const StrainLimit* limit = cloth.findProjection<StrainLimit>();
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

// The default cloth, its pins and gravity are symmetric under x -> -x with particle (i, j) ->
// (i, n - 1 - j), and so is every sweep (Chebyshev's step is coordinate by coordinate): the
// cloth hanging from the start keeps the symmetry up to round-off (about 1e-14 m after 20 s,
// plain or accelerated at the default ρ). An acceleration that overshoots breaks it: at ρ = 0.95
// the hanging cloth under RK4 settles 1.7e-4 m off its mirror image within 5 s.
class StrainLimitSymmetry : public ::testing::TestWithParam<Run> {};

TEST_P(StrainLimitSymmetry, TheHangingClothStaysMirrorSymmetric) {
  const auto [solver, h] = GetParam();
  const ClothParams params;
  Simulation sim(std::make_unique<ClothSystem>(params), findStepper(solver)->make(), h);
  const long steps = std::lround(kUntil / h);
  for (long k = 0; k < steps; ++k) ASSERT_TRUE(sim.step()) << *sim.divergence();
  const ConstPoints x = positions(sim.system().state());
  const int n = params.n;
  double worst = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Eigen::Vector3d mirror = x.col(i * n + (n - 1 - j));
      mirror.x() = -mirror.x();
      worst = std::max(worst, (x.col(i * n + j) - mirror).norm());
    }
  EXPECT_LE(worst, 1e-10) << "largest distance of a particle from its partner's mirror image";
  std::printf("%c h = %g: %.1e m off the mirror image after %g s\n", solver, h, worst, kUntil);
}

INSTANTIATE_TEST_SUITE_P(DefaultCloth, StrainLimitSymmetry,
                         ::testing::Values(Run{'r', 0.01}, Run{'v', 0.01}),
                         [](const auto& info) { return std::string(1, info.param.solver); });

// Chebyshev's acceleration changes how fast the sweeps converge, not what they converge to: at
// the largest ρ a scene may give (kMaxChebyshev) the cloth that falls, hangs and swings never
// moves faster than with plain sweeps, by more than the sweeps' own spread. Beyond it the
// overshoot feeds itself: ρ = 0.999 gave the 15 x 15 cloth thousands of joules where plain
// sweeps give about one and a half, with every spring within its limit.
double largestKineticEnergy(int n, double rho) {
  ClothParams params;
  params.n = n;
  params.strainLimit->chebyshev = rho;
  const double h = 0.01;
  Simulation sim(std::make_unique<ClothSystem>(params), findStepper('r')->make(), h);
  auto& cloth = static_cast<ClothSystem&>(sim.system());
  double largest = 0.0;
  for (long k = 0; k < std::lround(kUntil / h); ++k) {
    if (k == std::lround(kSwingFrom / h)) cloth.swing().toggle(cloth.time());
    if (!sim.step()) return std::numeric_limits<double>::infinity();
    // T = Σ m_i |v_i|² / 2
    const ConstPoints v = velocities(cloth.state());
    largest = std::max(
        largest,
        0.5 * (v.colwise().squaredNorm().transpose().array() * cloth.masses().array()).sum());
  }
  return largest;
}

TEST(StrainLimitChebyshev, TheLargestAcceptedRhoAddsNoEnergy) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "20 s of two cloths, twice: optimized, unsanitized builds";
#endif
  for (int n : {15, 32}) {
    const double plain = largestKineticEnergy(n, 0.0);
    const double accelerated = largestKineticEnergy(n, StrainLimitParams::kMaxChebyshev);
    EXPECT_LE(accelerated, 1.1 * plain) << n << " x " << n;
    std::printf("%d x %d: largest kinetic energy %.4g J plain, %.4g J at rho = %g\n", n, n, plain,
                accelerated, StrainLimitParams::kMaxChebyshev);
  }
}

// Beyond the bound (a program may set any ρ) the run that feeds itself is a divergence, by the
// energy check, though every coordinate and every spring stays within its bound.
TEST(StrainLimitChebyshev, AnOvershootThatFeedsTheClothIsADivergence) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "20 s of a cloth: optimized, unsanitized builds";
#endif
  ClothParams params;
  params.strainLimit->chebyshev = 0.999;
  const double h = 0.01;
  Simulation sim(std::make_unique<ClothSystem>(params), findStepper('r')->make(), h);
  const long steps = sim.advance(std::lround(kUntil / h));
  ASSERT_LT(steps, std::lround(kUntil / h)) << "no divergence in 20 s";
  EXPECT_NE(sim.divergence()->find("the energy has been beyond"), std::string::npos)
      << *sim.divergence();
  std::printf("rho = 0.999: %s\n", sim.divergence()->c_str());
}

}  // namespace
}  // namespace a3
