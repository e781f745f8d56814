// evalF reads only the state it is given and never touches the stored one.

#include <gtest/gtest.h>

#include <random>

#include "scene/scene_registry.h"
#include "systems/simple_system.h"

namespace a3 {
namespace {

class EvalFPurity : public ::testing::TestWithParam<std::string> {};

TEST_P(EvalFPurity, DerivativeOfTheGivenStateLeavesTheStoredOneAlone) {
  SceneOptions o;
  o.clothSize = 6;
  auto sys = findScene(GetParam())->make(o).system;
  auto twin = findScene(GetParam())->make(o).system;
  const State stored = sys->state();
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 0.2);
  State other = stored;
  for (Eigen::Index k = 0; k < other.size(); ++k) other[k] += g(rng);

  State f;
  sys->evalF(other, 0.25, f);
  EXPECT_EQ(sys->state(), stored) << "evalF changed the stored state";
  EXPECT_EQ(sys->time(), 0.0);

  // The same derivative as a system whose stored state *is* `other`.
  twin->setState(other, 0.25);
  State g2;
  twin->evalF(twin->state(), 0.25, g2);
  EXPECT_EQ(f, g2);
  // ... and not the derivative at the stored state.
  State f0;
  sys->evalF(stored, 0.25, f0);
  EXPECT_NE(f, f0);
}

INSTANTIATE_TEST_SUITE_P(AllScenes, EvalFPurity,
                         ::testing::Values("simple", "pendulum", "chain", "cloth"));

TEST(SimpleSystem, DerivativeIsMinusYXZero) {
  SimpleSystem s;
  State X(3), f;
  X << 0.3, -2.0, 5.0;
  s.evalF(X, 0.0, f);
  EXPECT_EQ(f, Eigen::Vector3d(2.0, 0.3, 0.0));
}

}  // namespace
}  // namespace a3
