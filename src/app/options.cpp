#include "options.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "a3/rk45.h"
#include "a3/scene_builder.h"
#include "a3/scene_json.h"
#include "a3/stepper_registry.h"

namespace a3::app {

namespace {

constexpr int kMaxClothSize = 1024;
constexpr int kMaxImageSide = 8192;

struct BadArgument : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A positive finite number, or BadArgument naming what was wrong.
double parseStepSize(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double h = std::strtod(begin, &end);
  if (end == begin || *end != '\0')
    throw BadArgument("stepsize '" + text + "' is not a number; expected a positive number of "
                      "seconds such as 0.01");
  if (!std::isfinite(h))
    throw BadArgument("stepsize '" + text + "' is not finite; expected a positive number of "
                      "seconds such as 0.01");
  if (!(h > 0.0))
    throw BadArgument("stepsize '" + text + "' is not positive; expected a positive number of "
                      "seconds such as 0.01");
  return h;
}

/// Reads one --size value: "N" sets the cloth grid, "WxH" the image size.
void applySize(const std::string& text, Options& opts) {
  int a = 0, b = 0;
  char x = 0, extra = 0;
  const int got = std::sscanf(text.c_str(), "%d%c%d%c", &a, &x, &b, &extra);
  if (got == 1) {
    if (a < 2 || a > kMaxClothSize)
      throw BadArgument("--size " + text + ": the cloth grid must be an integer from 2 to " +
                        std::to_string(kMaxClothSize));
    opts.scene.clothSize = a;
    return;
  }
  if (got == 3 && (x == 'x' || x == 'X')) {
    if (a < 1 || b < 1 || a > kMaxImageSide || b > kMaxImageSide)
      throw BadArgument("--size " + text + ": image sides must be from 1 to " +
                        std::to_string(kMaxImageSide) + " pixels");
    opts.imageWidth = a;
    opts.imageHeight = b;
    return;
  }
  throw BadArgument("--size '" + text + "' is neither a cloth grid size N (e.g. 15) nor an "
                    "image size WxH (e.g. 800x600)");
}

}  // namespace

double defaultStep(const SceneSpec& spec, const StepperInfo& stepper) {
  return spec.solver == stepper.letter ? spec.stepSize : stepper.defaultStep;
}

void selectScene(Options& opts, const SceneInfo& scene) {
  opts.system = std::string(scene.name);
  opts.sceneFile.clear();
  opts.spec = scene.spec(opts.scene);
  if (!opts.stepGiven) opts.h = defaultStep(opts.spec, *findStepper(opts.solver));
}

long Options::stepCount(double defaultUntil) const {
  if (steps >= 0) return steps;
  const double T = until >= 0 ? until : defaultUntil;
  // The smallest number of steps that reaches T (up to round-off in T / h).
  return static_cast<long>(std::ceil(T / h - 1e-9));
}

void addCommonOptions(CLI::App& app, Options& opts, std::string& solverArg,
                      std::string& stepArg) {
  std::string solverHelp = "solver letter: ";
  for (const StepperInfo& s : steppers()) {
    solverHelp += "\n  ";
    solverHelp += s.letter;
    solverHelp += "  " + std::string(s.name) + ": " + std::string(s.description) +
                  " (default step " + CLI::detail::to_string(s.defaultStep) + ")";
  }
  app.add_option("solver", solverArg, solverHelp)->required();
  app.add_option("stepsize", stepArg,
                 "positive step size in seconds (default: the solver's own, listed above)");
  auto* system = app.add_option("--system", opts.system, "scene to simulate: " + sceneNames())
                     ->capture_default_str();
  auto* scene = app.add_option("--scene", opts.sceneFile,
                               "a JSON scene file (see scenes/); instead of --system");
  scene->excludes(system);
  app.add_flag("--print-scene", opts.printScene,
               "print the complete scene (every default filled in) as JSON that --scene reads "
               "back, and exit");
  app.add_option("--size", opts.sizes,
                 "N: cloth grid N x N (2.." + std::to_string(kMaxClothSize) +
                     ", default 15); WxH: image size in pixels (default 800x600); may be given "
                     "twice")
      ->expected(1)
      ->take_all();
  auto* steps = app.add_option("--steps", opts.steps, "number of steps to run (>= 0)");
  auto* until = app.add_option("--until", opts.until, "simulated seconds to run (>= 0)");
  steps->excludes(until);
  app.add_option("--csv", opts.csv,
                 "write the trajectory: step,t,particle,x,y,z[,vx,vy,vz], full precision");
  app.add_option("--every", opts.every, "record every K-th step in the CSV (K >= 1)")
      ->capture_default_str();
  app.add_option("--tol", opts.tol,
                 "relative and absolute error tolerance of the adaptive solver a (0 < tol < 1)")
      ->capture_default_str();
}

std::optional<int> parse(CLI::App& app, int argc, char** argv, Options& opts,
                         const std::string& solverArg, const std::string& stepArg) {
  const std::string prog = app.get_name();
  try {
    app.parse(argc, argv);
    const StepperInfo* stepper =
        solverArg.size() == 1 ? findStepper(solverArg[0]) : nullptr;
    if (!stepper)
      throw BadArgument("unknown solver '" + solverArg + "'; expected one of " +
                        stepperLetters());
    opts.solver = stepper->letter;
    for (const std::string& s : opts.sizes) applySize(s, opts);
    if (!opts.sceneFile.empty()) {
      opts.spec = loadSceneFile(opts.sceneFile);
      if (auto* cloth = std::get_if<ClothParams>(&opts.spec.system); cloth && opts.scene.clothSize)
        cloth->n = *opts.scene.clothSize;
    } else {
      const SceneInfo* scene = findScene(opts.system);
      if (!scene)
        throw BadArgument("unknown system '" + opts.system + "'; expected one of " +
                          sceneNames());
      opts.spec = scene->spec(opts.scene);
    }
    opts.stepGiven = !stepArg.empty();
    opts.h = opts.stepGiven ? parseStepSize(stepArg) : defaultStep(opts.spec, *stepper);
    if (app.count("--steps") && opts.steps < 0)
      throw BadArgument("--steps " + std::to_string(opts.steps) +
                        " is negative; expected a whole number >= 0");
    if (app.count("--until") && !(opts.until >= 0 && std::isfinite(opts.until)))
      throw BadArgument("--until must be a finite number of seconds >= 0");
    if (app.count("--tol") && !(opts.tol > 0 && opts.tol < 1))
      throw BadArgument("--tol must be a number between 0 and 1 (exclusive), such as 1e-6");
    if (opts.every < 1)
      throw BadArgument("--every " + std::to_string(opts.every) +
                        " is not positive; expected a whole number >= 1");
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\nRun '%s --help' for the accepted arguments.\n",
                 prog.c_str(), e.what(), prog.c_str());
    return 2;
  } catch (const BadArgument& e) {
    std::fprintf(stderr, "%s: error: %s\n", prog.c_str(), e.what());
    return 2;
  } catch (const SceneError& e) {
    std::fprintf(stderr, "%s: error: %s\n", prog.c_str(), e.what());
    return 2;
  }
  return std::nullopt;
}

std::optional<std::string> unsuitable(char letter, double h, const SceneSpec& spec) {
  const StepperInfo* stepper = findStepper(letter);
  if (!stepper) return "there is no solver " + std::string(1, letter);
  const std::string solver = std::string(1, letter) + " (" + std::string(stepper->name) + ")";
  if (stepper->mechanicalOnly && std::holds_alternative<SimpleParams>(spec.system))
    return "solver " + solver + " needs particles with masses and forces; " + spec.name +
           " has none";
  const auto limit = spec.stableSteps.find(letter);
  if (limit != spec.stableSteps.end() && h > limit->second) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "solver %s at h = %g explodes on %s (stable up to h = %.2g)",
                  solver.c_str(), h, spec.name.c_str(), limit->second);
    return std::string(buf);
  }
  return std::nullopt;
}

std::string stabilityAdvice(char letter, const SceneSpec& spec) {
  std::string advice;
  char buf[200];
  const auto limit = spec.stableSteps.find(letter);
  if (limit != spec.stableSteps.end()) {
    std::snprintf(buf, sizeof buf, "on %s, %c is stable up to h = %.2g", spec.name.c_str(),
                  letter, limit->second);
    advice = buf;
  }
  if (spec.solver != letter) {
    std::snprintf(buf, sizeof buf, "%sthe scene's own solver %c holds at h = %.4g",
                  advice.empty() ? "" : "; ", spec.solver, spec.stepSize);
    advice += buf;
  }
  return advice;
}

std::unique_ptr<TimeStepper> makeStepper(const Options& opts) {
  const StepperInfo* stepper = findStepper(opts.solver);
  if (!stepper) throw std::invalid_argument("unknown solver");
  std::unique_ptr<TimeStepper> solver = stepper->make();
  if (auto* adaptive = dynamic_cast<RK45*>(solver.get())) adaptive->setTolerance(opts.tol);
  return solver;
}

Scene makeScene(const Options& opts) { return buildScene(opts.spec); }

Simulation makeSimulation(const Options& opts, CameraSpec* camera) {
  std::unique_ptr<TimeStepper> solver = makeStepper(opts);
  Scene made = makeScene(opts);
  if (camera) *camera = made.camera;
  return Simulation(std::move(made.system), std::move(solver), opts.h);
}

}  // namespace a3::app
