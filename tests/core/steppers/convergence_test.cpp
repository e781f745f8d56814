// Measured convergence order of the explicit steppers against the exact solution.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "a3/stepper_registry.h"
#include "systems/simple_system.h"

namespace a3 {
namespace {

/// |X(T) - exact(T)| on SimpleSystem after T / h steps of the stepper with this letter.
double globalError(char letter, double h, double T) {
  SimpleSystem sys;
  auto stepper = findStepper(letter)->make();
  const long n = std::lround(T / h);
  for (long k = 0; k < n; ++k) stepper->takeStep(sys, h);
  return (sys.state() - sys.exact(sys.time())).norm();
}

struct OrderCase {
  char letter;
  int expected;
  double h;  // coarse step of the halving pair: in the asymptotic range, far from round-off
};

class ConvergenceOrder : public ::testing::TestWithParam<OrderCase> {};

TEST_P(ConvergenceOrder, MatchesTheoryUnderStepHalving) {
  const OrderCase c = GetParam();
  const double T = 1.0;
  const double coarse = globalError(c.letter, c.h, T);
  const double fine = globalError(c.letter, c.h / 2, T);
  const double order = std::log2(coarse / fine);
  std::printf("measured order of %c: %.3f (errors %.3g at h = %g, %.3g at h = %g)\n", c.letter,
              order, coarse, c.h, fine, c.h / 2);
  EXPECT_NEAR(order, c.expected, 0.1) << "errors " << coarse << " and " << fine;
  EXPECT_EQ(findStepper(c.letter)->make()->order(), c.expected);
}

INSTANTIATE_TEST_SUITE_P(Explicit, ConvergenceOrder,
                         ::testing::Values(OrderCase{'e', 1, 1e-3}, OrderCase{'t', 2, 1e-2},
                                           OrderCase{'r', 4, 5e-2}),
                         [](const auto& info) { return std::string(1, info.param.letter); });

double radius(const State& X) { return std::hypot(X[0], X[1]); }

TEST(SimpleSystem, EulerSpiralsOutwardEveryStep) {
  SimpleSystem sys;
  auto euler = findStepper('e')->make();
  double r = radius(sys.state());
  for (int k = 0; k < 1000; ++k) {
    euler->takeStep(sys, 0.05);
    const double next = radius(sys.state());
    // |(x - h y, y + h x)| = r sqrt(1 + h²)
    ASSERT_NEAR(next / r, std::sqrt(1 + 0.05 * 0.05), 1e-12) << "step " << k;
    r = next;
  }
}

TEST(SimpleSystem, TrapezoidalGrowsLessThanEulerAtEqualStep) {
  for (double h : {0.01, 0.05, 0.2}) {
    SimpleSystem a, b;
    auto euler = findStepper('e')->make();
    auto trap = findStepper('t')->make();
    for (int k = 0; k < 200; ++k) {
      const double ra = radius(a.state()), rb = radius(b.state());
      euler->takeStep(a, h);
      trap->takeStep(b, h);
      EXPECT_GT(radius(b.state()), rb) << "the trapezoidal rule also spirals outward";
      EXPECT_LT(radius(b.state()) / rb, radius(a.state()) / ra);
    }
  }
}

}  // namespace
}  // namespace a3
