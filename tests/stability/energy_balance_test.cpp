// The energy check never stops a sane run: every built-in scene under the solvers the handout
// does not name (symplectic and implicit Euler, RK45, XPBD) at their default steps, 10 simulated
// seconds with the swing and the wind switched on and off (the handout's own solvers run 60 s
// in handout_commands_test.cpp). Each prints how close it came to the bound, (E - E(0) - W) / S
// against 10 (system/energy_check.h).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "a3/mechanical_system.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
#include "system/energy_check.h"

namespace a3 {
namespace {

class EnergyBalance : public ::testing::TestWithParam<std::tuple<char, std::string>> {};

TEST_P(EnergyBalance, HoldsForTenSecondsOfSwingAndWind) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "10 simulated seconds per scene and solver: optimized, unsanitized builds";
#endif
  const auto& [letter, name] = GetParam();
  const SceneSpec spec = findScene(name)->spec(SceneOptions{});
  const StepperInfo* stepper = findStepper(letter);
  if (stepper->mechanicalOnly && !spec.system.type().mechanical)
    GTEST_SKIP() << "not a mechanical system";
  if (!stepper->rigidConstraints && spec.hasRigidConstraints())
    GTEST_SKIP() << "the solver cannot step rigid constraints";
  if (letter == 'v' && name == "double-pendulum")
    GTEST_SKIP() << "symplectic Euler gains energy on it: SymplecticEuler.OnTheDoublePendulum";
  const double h = spec.solver == letter ? spec.stepSize : stepper->defaultStep;
  const auto limit = spec.stableSteps.find(letter);
  if (limit != spec.stableSteps.end() && h > limit->second)
    GTEST_SKIP() << "beyond the scene's quoted stable step: the window takes the scene's solver";
  Scene scene = buildScene(spec);
  ParticleSystem& sys = *scene.system;
  auto* mech = dynamic_cast<MechanicalSystem*>(&sys);  // the simple system is none
  Simulation sim(std::move(scene.system), stepper->make(), h);
  // s at 1 s and 6 s (the swing then ends with its period), d at 3 s and 8 s.
  const std::vector<double> swingToggles = {1, 6}, windToggles = {3, 8};
  std::size_t nextSwing = 0, nextWind = 0;
  const long steps = std::lround(std::ceil(10.0 / h - 1e-9));
  for (long k = 0; k < steps; ++k) {
    const double t = sys.time();
    if (mech && nextSwing < swingToggles.size() && t >= swingToggles[nextSwing]) {
      mech->swing().toggle(t);
      ++nextSwing;
    }
    if (mech && nextWind < windToggles.size() && t >= windToggles[nextWind]) {
      toggleWind(sys, spec);
      ++nextWind;
    }
    ASSERT_TRUE(sim.step()) << *sim.divergence();
  }
  EXPECT_LT(sim.largestEnergyExcess(), EnergyCheck::kSlack);
  std::printf("%s, %c at h = %g: largest energy excess %.3g S\n", name.c_str(), letter, h,
              sim.largestEnergyExcess());
}

std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const SceneInfo& s : scenes()) out.emplace_back(s.name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(EveryScene, EnergyBalance,
                         ::testing::Combine(::testing::Values('v', 'i', 'a', 'x'),
                                            ::testing::ValuesIn(names())),
                         [](const auto& info) {
                           std::string name = std::string(1, std::get<0>(info.param)) + "_" +
                                              std::get<1>(info.param);
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

// Symplectic Euler with Witkin's constraint force (it depends on v) is not symplectic: on the
// chaotic double pendulum at h = 0.002 it gains energy (29 J at the start, about 1000 J by
// 32 s) until the energy check stops the run and advises a smaller step; a step four times
// smaller holds the handout's minute.
TEST(SymplecticEuler, OnTheDoublePendulumGainsEnergyUntilTheCheckStopsIt) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "a simulated minute at h = 5e-4: optimized, unsanitized builds";
#endif
  for (const double h : {2e-3, 5e-4}) {
    Scene scene = buildScene(findScene("double-pendulum")->spec(SceneOptions{}));
    Simulation sim(std::move(scene.system), findStepper('v')->make(), h);
    const long steps = std::lround(60.0 / h);
    const long taken = sim.advance(steps);
    if (h > 1e-3) {
      ASSERT_LT(taken, steps);
      EXPECT_NE(sim.divergence()->find("the energy has been beyond"), std::string::npos)
          << *sim.divergence();
      EXPECT_TRUE(sim.system().state().allFinite());
    } else {
      EXPECT_EQ(taken, steps) << *sim.divergence();
    }
    std::printf("h = %g: %s\n", h, sim.divergence().value_or("held 60 s").c_str());
  }
}

}  // namespace
}  // namespace a3
