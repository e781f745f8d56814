// Drift of the rigid constraints over long runs: held below 1e-8 by the projection for 100 s,
// and without feedback or projection a drift that shrinks with h at the stepper's order.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "constraints/rigid_constraints.h"
#include "systems/constrained_systems.h"

namespace a3 {
namespace {

using Maker = std::function<std::unique_ptr<MechanicalSystem>(const DriftControl&)>;

struct DriftRun {
  double c = 0.0, rate = 0.0;  // max |C|, max |Ċ|
  long steps = 0;
  std::string divergence;
};

DriftRun run(const Maker& make, const DriftControl& drift, char letter, double h, double T) {
  auto owned = make(drift);
  MechanicalSystem& s = *owned;
  Simulation sim(std::move(owned), findStepper(letter)->make(), h);
  const long n = std::lround(T / h);
  DriftRun out;
  for (long k = 0; k < n; ++k) {
    if (!sim.step()) {
      out.divergence = *sim.divergence();
      break;
    }
    ++out.steps;
    const ConstPoints x = positions(s.state()), v = velocities(s.state());
    out.c = std::max(out.c, s.rigidConstraints().violation(x));
    out.rate = std::max(out.rate, s.rigidConstraints().rateViolation(x, v));
  }
  return out;
}

std::unique_ptr<MechanicalSystem> bead(const DriftControl& drift) {
  BeadParams p;
  p.startAngle = 2.0;
  p.drift = drift;
  return makeBead(p);
}

std::unique_ptr<MechanicalSystem> doublePendulum(const DriftControl& drift) {
  DoublePendulumParams p;
  p.drift = drift;
  return makeDoublePendulum(p);
}

std::unique_ptr<MechanicalSystem> chain(const DriftControl& drift) {
  RodChainParams p;
  p.drift = drift;
  return makeRodChain(p);
}

struct Held {
  const char* label;
  Maker make;
  char letter;
  /// Symplectic Euler with the bead's constraint force (which depends on v) is not symplectic:
  /// the bead gains energy (13.9 J at the start, 27 J at 32 s, 47 J at 40 s), and the energy
  /// check stops the run once it has been beyond its bound for 0.25 s, near 44.5 s.
  bool stoppedForEnergy = false;
};

class ProjectionHolds : public ::testing::TestWithParam<Held> {};

TEST_P(ProjectionHolds, ViolationStaysBelow1e8ForAHundredSeconds) {
  const Held c = GetParam();
  const double h = findStepper(c.letter)->defaultStep;
  const DriftRun r = run(c.make, DriftControl{0.0, 0.0, true}, c.letter, h, 100.0);
  std::printf("%s, %c at h = %g: max |C| = %.2e, max |C'| = %.2e over 100 s\n", c.label, c.letter,
              h, r.c, r.rate);
  if (c.stoppedForEnergy) {
    EXPECT_NE(r.divergence.find("the energy has been beyond"), std::string::npos) << r.divergence;
    EXPECT_GT(r.steps * h, 40.0);
  } else {
    ASSERT_TRUE(r.divergence.empty()) << r.divergence;
  }
  EXPECT_LT(r.c, 1e-8);
  EXPECT_LT(r.rate, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Systems, ProjectionHolds,
                         ::testing::Values(Held{"bead", bead, 'e'}, Held{"bead", bead, 't'},
                                           Held{"bead", bead, 'r'}, Held{"bead", bead, 'a'},
                                           Held{"bead", bead, 'v', true},
                                           Held{"double_pendulum", doublePendulum, 'r'},
                                           Held{"double_pendulum", doublePendulum, 'a'},
                                           Held{"chain", chain, 'r'}, Held{"chain", chain, 'v'}),
                         [](const auto& info) {
                           return std::string(info.param.label) + "_" + info.param.letter;
                         });

struct OrderCase {
  char letter;
  int order;
  double h;  // the coarse step of the pair
};

class UncontrolledDrift : public ::testing::TestWithParam<OrderCase> {};

TEST_P(UncontrolledDrift, ShrinksWithTheStepAtTheMethodsOrder) {
  const OrderCase c = GetParam();
  const DriftControl none{0.0, 0.0, false};
  const double T = 10.0;
  const DriftRun coarse = run(bead, none, c.letter, c.h, T);
  const DriftRun fine = run(bead, none, c.letter, c.h / 2, T);
  ASSERT_TRUE(coarse.divergence.empty()) << coarse.divergence;
  ASSERT_TRUE(fine.divergence.empty()) << fine.divergence;
  const double order = std::log2(coarse.c / fine.c);
  std::printf(
      "bead, %c, no drift control, 10 s: max |C| %.3g at h = %g, %.3g at h = %g: "
      "order %.2f\n",
      c.letter, coarse.c, c.h, fine.c, c.h / 2, order);
  EXPECT_NEAR(order, c.order, 0.2);
  // It does drift: far above round-off.
  EXPECT_GT(fine.c, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Explicit, UncontrolledDrift,
                         ::testing::Values(OrderCase{'e', 1, 2e-4}, OrderCase{'t', 2, 4e-3},
                                           OrderCase{'r', 4, 4e-2}, OrderCase{'v', 1, 1e-3}),
                         [](const auto& info) { return std::string(1, info.param.letter); });

TEST(FeedbackDrift, TheFeedbackTermsBoundWhatWouldGrow) {
  // C̈ = -k_s C - k_d Ċ, critically damped at 10/s: the drift stays at the size of one step's
  // error instead of growing like t².
  const double h = findStepper('r')->defaultStep;
  const DriftRun none = run(bead, DriftControl{0.0, 0.0, false}, 'r', h, 100.0);
  const DriftRun feedback = run(bead, DriftControl{100.0, 20.0, false}, 'r', h, 100.0);
  std::printf("bead, RK4 at h = %g, 100 s: max |C| %.3g without feedback, %.3g with\n", h, none.c,
              feedback.c);
  EXPECT_GT(none.c, 1e-4);
  EXPECT_LT(feedback.c, 1e-2 * none.c);
}

}  // namespace
}  // namespace a3
