// Divergence detection: a blown-up step is reported with step and time, never stored.

#include "system/divergence.h"

#include <gtest/gtest.h>

#include <limits>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

TEST(Divergence, FindsNaNInfAndHugeEntries) {
  State X = State::Zero(6);
  EXPECT_FALSE(findDivergence(X));
  X[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(findDivergence(X));
  X[3] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(findDivergence(X));
  X[3] = 2 * kDivergenceBound;
  EXPECT_TRUE(findDivergence(X));
}

TEST(Divergence, EulerOnTheClothAtALargeStepStopsWithAMessage) {
  auto cloth = std::make_unique<ClothSystem>();
  Simulation sim(std::move(cloth), findStepper('e')->make(), 0.05);
  const long taken = sim.advance(100000);
  EXPECT_LT(taken, 100000);
  ASSERT_TRUE(sim.divergence());
  EXPECT_NE(sim.divergence()->find("diverged at step " + std::to_string(taken + 1)),
            std::string::npos)
      << *sim.divergence();
  EXPECT_NE(sim.divergence()->find("smaller step"), std::string::npos);
  EXPECT_FALSE(findDivergence(sim.system().state())) << "the stored state must stay sane";
  EXPECT_FALSE(sim.step()) << "a diverged simulation takes no more steps until reset";
  sim.reset();
  EXPECT_TRUE(sim.step());
}

}  // namespace
}  // namespace a3
