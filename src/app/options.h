#pragma once
// The command line both front ends share, parsed with CLI11: the solver letter and step size,
// the scene (--system, --scene, --size, --print-scene), --tol, --preconditioner, and the run
// options (--steps,
// --until, --csv, --every) that a3-headless honours and the window refuses. A bad value ends
// the program with exit status 2 and one line naming the option, what was found and what is
// accepted.

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "a3/preconditioner.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "scene/scene_registry.h"
#include "scene/scene_spec.h"

namespace a3::app {

/// The most steps one run may take (a3-headless): far more than any run can do, and a count
/// that every conversion from a duration can be checked against.
inline constexpr long kMaxSteps = 1000000000000000L;  // 10^15
/// Simulated seconds a3-headless runs when given neither --steps nor --until.
inline constexpr double kDefaultUntil = 5.0;

struct Options {
  char solver = 'r';
  double h = 0.0;          ///< the solver's default when not given
  bool stepGiven = false;  ///< the user gave a step size (it then holds for every scene)
  std::string system = "cloth";
  std::string sceneFile;           ///< --scene FILE
  bool sceneNamed = false;         ///< --system or --scene was given
  bool printScene = false;         ///< --print-scene
  SceneSpec spec;                  ///< the scene to run: --scene's file or --system's built-in
  std::vector<std::string> sizes;  ///< raw --size values: N (cloth grid) or WxH (image)
  SceneOptions scene;
  int imageWidth = 800, imageHeight = 600;
  bool runOptions = false;  ///< --steps, --until, --csv, --every are honoured (addRunOptions)
  long steps = 0;           ///< steps to run: --steps, ceil(--until / h) or the default duration
  std::string csv;
  long every = 1;
  double tol = 1e-6;   ///< --tol: relative and absolute tolerance of adaptive solvers (a)
  int substeps = 0;    ///< --substeps: the position-based solver's (x); 0: its default
  int iterations = 1;  ///< --iterations: its sweeps a substep
  /// --preconditioner: implicit Euler's, for every scene; else each scene's own.
  std::optional<Preconditioner> preconditioner;
  /// --swing START[:STOP]: when the pins swing by themselves, for every scene (the times of
  /// SwingParams); else each scene's own.
  std::optional<std::pair<double, double>> swing;
  /// The raw text of the numeric options, converted and checked by parse.
  std::string stepsArg, untilArg, everyArg, tolArg, preconditionerArg, threadsArg, swingArg,
      substepsArg, iterationsArg;
};

/// Adds the shared positionals and options to app, writing into opts.
void addCommonOptions(CLI::App& app, Options& opts, std::string& solverArg, std::string& stepArg);
/// Adds --steps, --until, --csv and --every. When not honoured (the window, which runs in real
/// time) they are hidden and parse refuses them with a message saying so.
void addRunOptions(CLI::App& app, Options& opts, bool honoured);

/// Parses argv into app. Returns an exit status to leave with (0 after --help, 2 after a bad
/// argument, with one line on stderr naming the option, what was found and what is accepted),
/// or nothing when the program should go on.
std::optional<int> parse(CLI::App& app, int argc, char** argv, Options& opts,
                         const std::string& solverArg, const std::string& stepArg);

/// Without a step size: the scene's own when it was made for this solver, else the solver's.
double defaultStep(const SceneSpec& spec, const StepperInfo& stepper);

/// Writes text to stdout, keeping the reason of a failed write for finishOutput (a long text
/// reaches the device while it is written, and the flush at the end may find no reason).
void writeOut(const std::string& text);
/// Flushes stdout; on a write error (a full disk, a closed pipe) says so on stderr and returns
/// 2, else status.
int finishOutput(const std::string& prog, int status);

/// Inside a catch block: the one line of the error being handled, what() of an exception, or
/// for an allocation that failed (on any thread: the helper threads pass theirs on) what ran
/// out and what to try.
std::string errorMessage();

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
/// The stepper of opts' solver, set up with its options (the tolerance of RK45, implicit
/// Euler's preconditioner: --preconditioner's, else the scene's).
std::unique_ptr<TimeStepper> makeStepper(const Options& opts);

/// The scene of opts (its system, camera, default solver); throws std::invalid_argument when
/// the parameters cannot make a system.
Scene makeScene(const Options& opts);
/// A simulation of opts' scene and solver; throws std::invalid_argument on a bad combination
/// (such as a solver that needs a mechanical system on the simple system).
/// When camera is given, it receives the scene's starting camera.
Simulation makeSimulation(const Options& opts, CameraSpec* camera = nullptr);

}  // namespace a3::app
