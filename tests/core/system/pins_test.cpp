// Pinned particles stay where they are under every stepper.

#include <gtest/gtest.h>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

class PinsHold : public ::testing::TestWithParam<char> {};

TEST_P(PinsHold, PinnedCornersDoNotMove) {
  ClothParams p = ClothParams::classic();
  p.n = 8;
  auto cloth = std::make_unique<ClothSystem>(p);
  ClothSystem& c = *cloth;
  const State X0 = c.state();
  Simulation sim(std::move(cloth), findStepper(GetParam())->make(), 5e-4);
  ASSERT_EQ(sim.advance(2000), 2000) << sim.divergence().value_or("");
  const ConstPoints x = positions(c.state()), x0 = positions(X0);
  for (const Pin& pin : c.pins()) {
    EXPECT_EQ(x.col(pin.particle), x0.col(pin.particle));
    EXPECT_EQ(velocities(c.state()).col(pin.particle), Eigen::Vector3d::Zero());
  }
  // ... while the rest of the cloth fell.
  EXPECT_LT(x(1, c.indexOf(p.n - 1, p.n / 2)), x0(1, c.indexOf(p.n - 1, p.n / 2)) - 0.1);
}

std::vector<char> allLetters() {
  std::vector<char> out;
  for (const StepperInfo& s : steppers()) out.push_back(s.letter);
  return out;
}

INSTANTIATE_TEST_SUITE_P(EveryStepper, PinsHold, ::testing::ValuesIn(allLetters()),
                         [](const auto& info) { return std::string(1, info.param); });

}  // namespace
}  // namespace a3
