#pragma once
// The command line both front ends share (DESIGN.md's contract), parsed with CLI11.

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "a3/scene_registry.h"
#include "a3/scene_spec.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"

namespace a3::app {

struct Options {
  char solver = 'r';
  double h = 0.0;  ///< the solver's default when not given
  bool stepGiven = false;  ///< the user gave a step size (it then holds for every scene)
  std::string system = "cloth";
  std::string sceneFile;    ///< --scene FILE
  bool printScene = false;  ///< --print-scene
  SceneSpec spec;           ///< the scene to run: --scene's file or --system's built-in
  std::vector<std::string> sizes;  ///< raw --size values: N (cloth grid) or WxH (image)
  SceneOptions scene;
  int imageWidth = 800, imageHeight = 600;
  long steps = -1;     ///< --steps, or -1
  double until = -1;   ///< --until, or -1
  std::string csv;
  long every = 1;
  double tol = 1e-6;  ///< --tol: relative and absolute tolerance of adaptive solvers (a)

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

/// Without a step size: the scene's own when it was made for this solver, else the solver's.
double defaultStep(const SceneSpec& spec, const StepperInfo& stepper);

/// Switches opts to a built-in scene (the `t` key): its spec, and its step size for this
/// solver unless the user gave one.
void selectScene(Options& opts, const SceneInfo& scene);

/// Why solver `letter` at step h should not run the scene of spec, or nothing: it needs a
/// mechanical system the scene does not have, or h is beyond the scene's measured stable step
/// for it (SceneSpec::stableSteps).
std::optional<std::string> unsuitable(char letter, double h, const SceneSpec& spec);
/// What to try after solver `letter` diverged on spec's scene: the largest stable step known
/// for it there, and the scene's own solver and step. Empty when nothing is known.
std::string stabilityAdvice(char letter, const SceneSpec& spec);
/// The stepper of opts' solver, set up with its options (the tolerance of RK45).
std::unique_ptr<TimeStepper> makeStepper(const Options& opts);

/// The scene of opts (its system, camera, default solver); throws std::invalid_argument when
/// the parameters cannot make a system.
Scene makeScene(const Options& opts);
/// A simulation of opts' scene and solver; throws std::invalid_argument on a bad combination.
/// When camera is given, it receives the scene's starting camera.
Simulation makeSimulation(const Options& opts, CameraSpec* camera = nullptr);

}  // namespace a3::app
