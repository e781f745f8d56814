#pragma once
// The command line both front ends share (DESIGN.md's contract), parsed with CLI11.

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "a3/scene_registry.h"
#include "a3/simulation.h"

namespace a3::app {

struct Options {
  char solver = 'r';
  double h = 0.0;  ///< the solver's default when not given
  std::string system = "cloth";
  std::vector<std::string> sizes;  ///< raw --size values: N (cloth grid) or WxH (image)
  SceneOptions scene;
  int imageWidth = 800, imageHeight = 600;
  long steps = -1;     ///< --steps, or -1
  double until = -1;   ///< --until, or -1
  std::string csv;
  long every = 1;

  /// Number of steps to run: --steps, or ceil(until / h), or the default duration.
  long stepCount(double defaultUntil) const;
};

/// Adds the shared positionals and options to app, writing into opts.
void addCommonOptions(CLI::App& app, Options& opts, std::string& solverArg,
                      std::string& stepArg);

/// Parses argv into app. Returns an exit status to leave with (0 after --help, 2 after a bad
/// argument, with one line on stderr naming the problem and what is accepted), or nothing when
/// the program should go on.
std::optional<int> parse(CLI::App& app, int argc, char** argv, Options& opts,
                         const std::string& solverArg, const std::string& stepArg);

/// A simulation of opts' system and solver; throws std::invalid_argument on a bad combination.
/// When camera is given, it receives the scene's starting camera.
Simulation makeSimulation(const Options& opts, CameraSpec* camera = nullptr);

}  // namespace a3::app
