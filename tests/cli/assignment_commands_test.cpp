// The handout's commands as a new user types them: `a3 t 0.01`, `a3 r 0.01`, `a3 r`, `a3 t`
// run every built-in scene that the window's `t` reaches with that solver for 60 simulated
// seconds without diverging (the window leaves a solver for the scene's own where
// app::unsuitable says it would explode).

#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "a3/stepper_registry.h"
#include "options.h"
#include "run_command.h"
#include "scene/scene_registry.h"

namespace {

struct Command {
  char solver;
  const char* step;  // "" for the solver's (or the scene's) default
};

class AssignmentCommand : public ::testing::TestWithParam<std::tuple<Command, std::string>> {};

TEST_P(AssignmentCommand, RunsSixtySecondsWithoutDiverging) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "60 simulated seconds per scene and solver: optimized, unsanitized builds";
#endif
  const auto& [command, scene] = GetParam();
  const a3::SceneInfo* info = a3::findScene(scene);
  ASSERT_NE(info, nullptr);
  const a3::SceneSpec spec = info->spec(a3::SceneOptions{});
  const double h = *command.step ? std::stod(command.step)
                                 : a3::app::defaultStep(spec, *a3::findStepper(command.solver));
  if (a3::app::unsuitable(command.solver, h, spec))
    GTEST_SKIP() << "the window takes " << scene << "'s own solver for " << command.solver;
  const a3::test::Result r =
      a3::test::runCommand(std::string(A3_HEADLESS) + " " + command.solver + " " + command.step +
                           " --system " + scene + " --until 60");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("t=60 "), std::string::npos) << r.out;
}

std::vector<std::string> sceneNames() {
  std::vector<std::string> out;
  for (const a3::SceneInfo& s : a3::scenes()) out.emplace_back(s.name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Handout, AssignmentCommand,
                         ::testing::Combine(::testing::Values(Command{'t', "0.01"},
                                                              Command{'r', "0.01"},
                                                              Command{'r', ""}, Command{'t', ""}),
                                            ::testing::ValuesIn(sceneNames())),
                         [](const auto& info) {
                           const Command& c = std::get<0>(info.param);
                           std::string name = std::string(1, c.solver) +
                                              (*c.step ? "_0_01_" : "_default_") +
                                              std::get<1>(info.param);
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
