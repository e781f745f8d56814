// The handout's commands on every scene the window's `t` reaches with them, as a person uses
// them: 60 simulated seconds with the swing (`s`) and the wind (`d`) switched on and off.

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

namespace a3 {
namespace {

struct Command {
  char solver;
  double h;  // 0: the solver's default (the scene's own step when it is the scene's solver)
};

/// Whether solver `letter` at h is one the window keeps on this scene (app::unsuitable's rule,
/// restated here because the stability suite links only the core).
bool reached(const SceneSpec& spec, char letter, double h) {
  if (findStepper(letter)->mechanicalOnly && !spec.system.type().mechanical) return false;
  if (!findStepper(letter)->rigidConstraints && spec.hasRigidConstraints()) return false;
  const auto limit = spec.stableSteps.find(letter);
  return limit == spec.stableSteps.end() || h <= limit->second;
}

class HandoutCommand : public ::testing::TestWithParam<std::tuple<Command, std::string>> {};

TEST_P(HandoutCommand, SwingAndWindOnAndOffForSixtySeconds) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "60 simulated seconds per scene and solver: optimized, unsanitized builds";
#endif
  const auto& [command, name] = GetParam();
  const SceneInfo* info = findScene(name);
  const SceneSpec spec = info->spec(SceneOptions{});
  const StepperInfo* stepper = findStepper(command.solver);
  const double h = command.h > 0                    ? command.h
                   : spec.solver == stepper->letter ? spec.stepSize
                                                    : stepper->defaultStep;
  if (!reached(spec, command.solver, h)) GTEST_SKIP() << "the window takes the scene's solver";
  Scene scene = buildScene(spec);
  ParticleSystem& sys = *scene.system;
  auto* mech = dynamic_cast<MechanicalSystem*>(&sys);
  Simulation sim(std::move(scene.system), stepper->make(), h);
  // s at 5 s and 25 s, d at 30 s and 50 s, with the swing on again from 35 s to 45 s.
  const std::vector<double> swingToggles = {5, 25, 35, 45}, windToggles = {30, 50};
  const long steps = std::lround(std::ceil(60.0 / h - 1e-9));
  std::size_t nextSwing = 0, nextWind = 0;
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
  EXPECT_GE(sys.time(), 60.0 - 1e-6);
  std::printf("%s, %c at h = %g: largest energy excess %.3g S\n", name.c_str(), command.solver, h,
              sim.largestEnergyExcess());
}

std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const SceneInfo& s : scenes()) out.emplace_back(s.name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(EveryScene, HandoutCommand,
                         ::testing::Combine(::testing::Values(Command{'t', 0.01},
                                                              Command{'r', 0.01}, Command{'r', 0},
                                                              Command{'t', 0}),
                                            ::testing::ValuesIn(names())),
                         [](const auto& info) {
                           const Command& c = std::get<0>(info.param);
                           std::string name = std::string(1, c.solver) +
                                              (c.h > 0 ? "_0_01_" : "_default_") +
                                              std::get<1>(info.param);
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace a3
