#include "options.h"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>

#include "a3/a3.h"
#include "a3/mechanical_system.h"
#include "a3/parallel.h"
#include "a3/stepper_registry.h"
#include "arguments.h"
#include "constraints/rigid_constraints.h"
#include "scene/did_you_mean.h"
#include "scene/printable.h"
#include "scene/scene_builder.h"
#include "scene/scene_json.h"
#include "steppers/small_steps.h"
#include "systems/cloth_system.h"

namespace a3::app {

namespace {

constexpr int kMaxClothSize = 1024;
constexpr int kMaxImageSide = 8192;
constexpr int kMaxSubsteps = 1000;
constexpr int kMaxIterations = 100;

const char* const kStepExpected = "a positive number of seconds such as 0.01";

/// A positive finite number, or BadArgument naming what was wrong.
double parseStepSize(const std::string& text) {
  const double h = parseFinite("stepsize", text, kStepExpected);
  if (!(h > 0.0))
    throw BadArgument("stepsize '" + text + "' is not positive; expected " + kStepExpected);
  return h;
}

/// Reads one --size value: "N" sets the cloth grid, "WxH" the image size.
void applySize(const std::string& text, Options& opts) {
  auto digits = [](const std::string& s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  };
  // Digits only, so no sign and no overflow: more than 9 digits is above every range anyway.
  auto value = [](const std::string& s) { return s.size() > 9 ? INT_MAX : std::stoi(s); };
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string::npos && digits(text)) {
    const int n = value(text);
    if (n < 2 || n > kMaxClothSize)
      throw BadArgument("--size " + text + ": the cloth grid must be an integer from 2 to " +
                        std::to_string(kMaxClothSize));
    opts.scene.clothSize = n;
    return;
  }
  if (x != std::string::npos && digits(text.substr(0, x)) && digits(text.substr(x + 1))) {
    const int a = value(text.substr(0, x)), b = value(text.substr(x + 1));
    if (a < 1 || b < 1 || a > kMaxImageSide || b > kMaxImageSide)
      throw BadArgument("--size " + text + ": image sides must be from 1 to " +
                        std::to_string(kMaxImageSide) + " pixels");
    opts.imageWidth = a;
    opts.imageHeight = b;
    return;
  }
  throw BadArgument("--size '" + printable(text, 40) +
                    "' is neither a cloth grid size N (e.g. "
                    "15) nor an image size WxH (e.g. 800x600)");
}

/// --swing START[:STOP] as the pair of times (STOP infinite when not given).
std::pair<double, double> parseSwing(const std::string& text) {
  const std::string expected =
      "START[:STOP], times in seconds from 0 with STOP at or after START, such as 2 or 2:10";
  const std::size_t colon = text.find(':');
  const double start = parseFinite("--swing", text.substr(0, colon), expected);
  const double stop = colon == std::string::npos
                          ? SwingParams::kNever
                          : parseFinite("--swing", text.substr(colon + 1), expected);
  if (!(start >= 0.0 && start <= 1e15 && stop >= start))
    throw BadArgument("--swing '" + printable(text, 40) + "': expected " + expected);
  return {start, stop};
}

/// The swing --swing asks for, on opts.spec.
void applySwing(Options& opts) {
  if (!opts.swing) return;
  opts.spec.swing.start = opts.swing->first;
  opts.spec.swing.stop = opts.swing->second;
}

std::string shortNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

/// The number of steps of the run: --steps, or the smallest count that reaches --until (or the
/// default duration). Every conversion is checked: a count that does not fit, or none at all
/// for a time > 0, is an error rather than a run of 0 steps.
long stepCount(const CLI::App& app, const Options& opts) {
  if (app.count("--steps"))
    return parseWhole("--steps", opts.stepsArg, 0, kMaxSteps, "a whole number of steps");
  double T = kDefaultUntil;
  std::string what = "the default duration " + shortNumber(kDefaultUntil) + " s";
  if (app.count("--until")) {
    const std::string expected = "a finite number of seconds >= 0";
    T = parseFinite("--until", opts.untilArg, expected);
    if (!(T >= 0))
      throw BadArgument("--until must be " + expected + "; found '" + opts.untilArg + "'");
    what = "--until " + opts.untilArg;
  }
  // The smallest number of steps that reaches T (up to round-off in T / h).
  const double n = std::ceil(T / opts.h - 1e-9);
  if (!(n <= static_cast<double>(kMaxSteps)))
    throw BadArgument(what + " at h = " + shortNumber(opts.h) + " s needs " + shortNumber(n) +
                      " steps; expected at most " + std::to_string(kMaxSteps) +
                      " steps (a shorter time or a larger step)");
  if (T > 0 && n < 1)
    throw BadArgument(what + " is shorter than one step h = " + shortNumber(opts.h) +
                      " s; expected a time of at least one step (or --steps N)");
  return n < 1 ? 0 : static_cast<long>(n);
}

/// What an option is for (its help text's first line), for messages.
std::string describe(const CLI::Option& o) {
  const std::string d = o.get_description();
  return d.substr(0, d.find('\n'));
}

/// Whether an option's value looks like an option: "--steps", "--x=1", "-h" (not "-" or "-1").
bool looksLikeOption(const std::string& v) {
  if (v.size() < 2 || v[0] != '-') return false;
  return v[1] == '-' || std::isalpha(static_cast<unsigned char>(v[1]));
}

/// An option given with an empty value (--scene '') is an error, never "not given"; a value
/// that is itself an option (--csv --steps 5: the value is missing) is refused, never taken.
void refuseMissingValues(const CLI::App& app, const std::string& letters) {
  for (const CLI::Option* o : app.get_options()) {
    if (o->get_expected_min() == 0) continue;  // a flag
    for (const std::string& v : o->results()) {
      const std::string expected =
          o->get_name() == "solver" ? "a solver letter: " + letters : "a value: " + describe(*o);
      if (v.empty())
        throw BadArgument(o->get_name() + ": found an empty value; expected " + expected);
      if (!o->nonpositional() || !looksLikeOption(v)) continue;
      const std::string name = o->get_name();
      const bool path = name == "--scene" || name == "--csv" || name == "--png" ||
                        name == "--frames" || name == "--obj" || name == "--screenshot";
      throw BadArgument(name + ": found the option '" + printable(v, 40) +
                        "' where its value belongs; expected " + expected +
                        (path ? " (a path that starts with '-' is given as ./NAME)" : ""));
    }
  }
}

/// The options a user can give, for messages: "--system, --scene, ...".
std::string optionNames(const CLI::App& app) {
  std::string out;
  for (const CLI::Option* o : app.get_options()) {
    if (o->get_group().empty() || !o->nonpositional()) continue;
    out += (out.empty() ? "" : ", ") + o->get_name();
  }
  return out;
}

/// CLI11's message as one line that says what is accepted.
std::string oneLine(const CLI::ParseError& e, const CLI::App& app) {
  const std::string prog = app.get_name();
  const std::string help = "run '" + prog + " --help' for the accepted arguments";
  const auto kind = static_cast<CLI::ExitCodes>(e.get_exit_code());
  if (kind == CLI::ExitCodes::ExtrasError) {
    std::string options, others;
    for (const std::string& a : app.remaining()) {
      std::string& list = a.size() > 1 && a[0] == '-' && a != "--" ? options : others;
      list += (list.empty() ? "'" : ", '") + printable(a, 40) + "'";
    }
    std::string out;
    if (!options.empty())
      out = "unknown option " + options + "; expected one of " + optionNames(app);
    if (!others.empty())
      out += (out.empty() ? "" : "; ") + std::string("unexpected argument ") + others +
             "; expected a solver letter, an optional step size and options (" + help + ")";
    if (!out.empty()) return out;
  }
  std::string what = e.what();
  for (char& c : what)
    if (c == '\n') c = ' ';
  // "--size: 1 required TEXT missing": say what the value is.
  if (kind == CLI::ExitCodes::ArgumentMismatch)
    if (const CLI::Option* o = app.get_option_no_throw(what.substr(0, what.find(':'))))
      return o->get_name() + ": a value is missing; expected " + describe(*o) + " (" + help + ")";
  if (kind == CLI::ExitCodes::RequiredError && what.rfind("solver", 0) == 0)
    return what + "; expected a solver letter: " + stepperLetters() + " (" + help + ")";
  return what + "; " + help;
}

// --tol, --preconditioner, --substeps and --iterations.
void parseSolverSettings(const CLI::App& app, Options& opts) {
  if (app.count("--tol")) {
    const std::string expected = "a number between 0 and 1 (exclusive), such as 1e-6";
    opts.tol = parseFinite("--tol", opts.tolArg, expected);
    if (!(opts.tol > 0 && opts.tol < 1))
      throw BadArgument("--tol must be " + expected + "; found '" + opts.tolArg + "'");
  }
  if (app.count("--preconditioner")) {
    opts.preconditioner = findPreconditioner(opts.preconditionerArg);
    if (!opts.preconditioner)
      throw BadArgument("--preconditioner must be one of " + preconditionerNames() + "; found '" +
                        printable(opts.preconditionerArg, 40) + "'");
  }
  if (app.count("--substeps"))
    opts.substeps = static_cast<int>(parseWhole("--substeps", opts.substepsArg, 1, kMaxSubsteps,
                                                "a whole number of substeps a step"));
  if (app.count("--iterations"))
    opts.iterations = static_cast<int>(parseWhole("--iterations", opts.iterationsArg, 1,
                                                  kMaxIterations, "a whole number of sweeps"));
}

}  // namespace

double defaultStep(const SceneSpec& spec, const StepperInfo& stepper) {
  return spec.solver == stepper.letter ? spec.stepSize : stepper.defaultStep;
}

void selectScene(Options& opts, const SceneInfo& scene) {
  opts.system = std::string(scene.name);
  opts.sceneFile.clear();
  opts.spec = scene.spec(opts.scene);
  applySwing(opts);
  if (!opts.stepGiven) opts.h = defaultStep(opts.spec, *findStepper(opts.solver));
}

void addCommonOptions(CLI::App& app, Options& opts, std::string& solverArg, std::string& stepArg) {
  std::string solverHelp = "solver letter: ";
  for (const StepperInfo& s : steppers()) {
    solverHelp += "\n  ";
    solverHelp += s.letter;
    solverHelp += "  " + std::string(s.name) + ": " + std::string(s.description) +
                  " (default step " + CLI::detail::to_string(s.defaultStep) + ")";
  }
  app.add_option("solver", solverArg, solverHelp)->required();
  app.add_option(
      "stepsize", stepArg,
      "positive step size in seconds (default: the scene's own step when the solver is the "
      "scene's own, else the solver's, listed above)");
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
                     ", default 15); WxH: image size in pixels (1.." +
                     std::to_string(kMaxImageSide) + ", default 800x600); may be given twice")
      ->expected(1)
      ->take_all();
  app.add_option("--tol", opts.tolArg,
                 "relative and absolute error tolerance of the adaptive solver a (0 < tol < 1, "
                 "default 1e-6)");
  app.add_option("--preconditioner", opts.preconditionerArg,
                 "implicit Euler's preconditioner: " + preconditionerNames() +
                     " (default: the scene's own; multigrid on the triangle scenes from "
                     "--size 48 on, else block-jacobi)");
  app.add_option("--substeps", opts.substepsArg,
                 "the position-based solver x's substeps a step (1.." +
                     std::to_string(kMaxSubsteps) + ", default " +
                     std::to_string(SmallSteps::kDefaultSubsteps) + ")");
  app.add_option("--iterations", opts.iterationsArg,
                 "solver x's sweeps over its constraints a substep (1.." +
                     std::to_string(kMaxIterations) + ", default 1)");
  app.add_option("--swing", opts.swingArg,
                 "START[:STOP]: the pins swing by themselves from START seconds, and stop at "
                 "the end of the period STOP falls in (default: only the s key swings them, or "
                 "a scene file's \"swing\")");
  app.add_option("--threads", opts.threadsArg,
                 "threads the physics may use (1.." + std::to_string(kMaxThreads) +
                     "; default 1, or the A3_THREADS environment variable); any count gives the "
                     "same results");
}

void addRunOptions(CLI::App& app, Options& opts, bool honoured) {
  opts.runOptions = honoured;
  auto* steps = app.add_option("--steps", opts.stepsArg,
                               "number of steps to run (0 to " + std::to_string(kMaxSteps) + ")");
  auto* until = app.add_option("--until", opts.untilArg, "simulated seconds to run (>= 0)");
  steps->excludes(until);
  auto* csv = app.add_option(
      "--csv", opts.csv, "write the trajectory: step,t,particle,x,y,z[,vx,vy,vz], full precision");
  auto* every = app.add_option("--every", opts.everyArg,
                               "record every K-th step in the CSV (K >= 1, "
                               "default 1)");
  if (!honoured)
    for (CLI::Option* o : {steps, until, csv, every}) o->group("");  // hidden from --help
}

std::optional<int> parse(CLI::App& app, int argc, char** argv, Options& opts,
                         const std::string& solverArg, const std::string& stepArg) {
  const std::string prog = app.get_name();
  try {
    app.parse(argc, argv);
    refuseMissingValues(app, stepperLetters());
    const StepperInfo* stepper = solverArg.size() == 1 ? findStepper(solverArg[0]) : nullptr;
    if (!stepper)
      throw BadArgument("unknown solver '" + printable(solverArg, 40) + "'; expected one of " +
                        stepperLetters());
    opts.solver = stepper->letter;
    if (!opts.runOptions)
      for (const char* name : {"--steps", "--until", "--csv", "--every"})
        if (app.count(name))
          throw BadArgument(std::string(name) + ": " + prog + " does not take it (the window " +
                            "runs in real time until it is closed, or for --quit-after N " +
                            "frames); a3-headless runs for --steps N or --until T and writes " +
                            "--csv FILE every --every K steps");
    for (const std::string& s : opts.sizes) applySize(s, opts);
    if (!opts.sceneFile.empty()) {
      opts.spec = loadSceneFile(opts.sceneFile);
      // The resized scene must still be one a scene file could hold (its pins and its
      // constraints' particles inside the new grid): what --print-scene prints must read back,
      // and the run must not fail later.
      if (opts.spec.system.get_if<ClothParams>() && opts.scene.clothSize) {
        const int n = *opts.scene.clothSize;
        try {
          opts.spec = resizedCloth(opts.spec, n, opts.sceneFile);
        } catch (const SceneError& e) {
          throw BadArgument("--size " + std::to_string(n) + " does not fit the scene: " + e.what());
        }
      }
    } else {
      const SceneInfo* scene = findScene(opts.system);
      if (!scene)
        throw BadArgument("unknown system '" + printable(opts.system, 40) + "'" +
                          didYouMean(opts.system, builtInScenes()) + "; expected one of " +
                          sceneNames());
      opts.spec = scene->spec(opts.scene);
    }
    if (app.count("--swing")) {
      if (!opts.spec.system.type().mechanical)
        throw BadArgument("--swing: the " + std::string(opts.spec.system.typeName()) +
                          " system has no pins to swing");
      opts.swing = parseSwing(opts.swingArg);
      applySwing(opts);
    }
    opts.sceneNamed = app.count("--system") + app.count("--scene") > 0;
    opts.stepGiven = app.count("stepsize") > 0;
    opts.h = opts.stepGiven ? parseStepSize(stepArg) : defaultStep(opts.spec, *stepper);
    parseSolverSettings(app, opts);
    if (app.count("--threads"))
      setThreadCount(static_cast<int>(
          parseWhole("--threads", opts.threadsArg, 1, kMaxThreads, "a whole number of threads")));
    if (opts.runOptions) {
      if (app.count("--every"))
        opts.every = parseWhole("--every", opts.everyArg, 1, kMaxSteps, "a whole number of steps");
      if (!opts.printScene) opts.steps = stepCount(app, opts);
    }
  } catch (const CLI::CallForHelp&) {
    writeOut(app.help());
    return finishOutput(prog, 0);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", prog.c_str(), oneLine(e, app).c_str());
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
  if (stepper->mechanicalOnly && !spec.system.type().mechanical)
    return "solver " + solver + " needs particles with masses and forces; " + spec.name +
           " has none";
  if (!stepper->rigidConstraints && spec.hasRigidConstraints())
    return "solver " + solver + " cannot step the rigid constraints of " + spec.name +
           " (it has no Jacobian of their force)";
  const auto limit = spec.stableSteps.find(letter);
  if (limit != spec.stableSteps.end() && h > limit->second) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "solver %s at h = %g explodes on %s (stable up to h = %.2g)",
                  solver.c_str(), h, spec.name.c_str(), limit->second);
    return std::string(buf);
  }
  return std::nullopt;
}

std::string errorMessage() {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    return "out of memory for this scene and its outputs; try a smaller grid (--size N), a "
           "smaller picture (--size WxH) or fewer threads";
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an unknown error";
  }
}

namespace {
int firstWriteError = 0;  ///< errno of the first failed writeOut, for finishOutput
}  // namespace

void writeOut(const std::string& text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() && firstWriteError == 0)
    firstWriteError = errno;
}

int finishOutput(const std::string& prog, int status) {
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    // A write that failed while the text filled the buffer set the error; the flush may not.
    const int err = errno ? errno : firstWriteError;
    std::fprintf(stderr, "%s: error: cannot write to standard output: %s\n", prog.c_str(),
                 err ? std::strerror(err) : "write error");
    return status != 0 ? status : 2;
  }
  return status;
}

std::string stabilityAdvice(char letter, const SceneSpec& spec) {
  std::string advice;
  char buf[200];
  const auto limit = spec.stableSteps.find(letter);
  if (limit != spec.stableSteps.end()) {
    std::snprintf(buf, sizeof buf, "on %s, %c is stable up to h = %.2g", spec.name.c_str(), letter,
                  limit->second);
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
  StepperOptions options;
  options.tolerance = opts.tol;
  options.preconditioner = opts.preconditioner.value_or(opts.spec.preconditioner);
  options.substeps = opts.substeps;
  options.iterations = opts.iterations;
  solver->configure(options);
  return solver;
}

Scene makeScene(const Options& opts) {
  try {
    return buildScene(opts.spec);
  } catch (const std::invalid_argument& e) {
    // What the file asks for cannot be built (a rod of length 0): say which file.
    if (opts.sceneFile.empty()) throw;
    throw std::invalid_argument(printable(opts.sceneFile, 1024) + ": " + e.what());
  }
}

Simulation makeSimulation(const Options& opts, CameraSpec* camera) {
  const StepperInfo* stepper = findStepper(opts.solver);
  if (!stepper) throw std::invalid_argument("unknown solver");
  std::unique_ptr<TimeStepper> solver = makeStepper(opts);
  Scene made = makeScene(opts);
  // Refused here, before any window or file exists, rather than by the first step.
  const MechanicalSystem* mech = made.system->mechanical();
  if (stepper->mechanicalOnly && !mech)
    throw std::invalid_argument("solver " + std::string(1, stepper->letter) + " (" +
                                std::string(stepper->name) +
                                ") needs a mechanical system (particles with masses and "
                                "forces); system '" +
                                std::string(made.system->name()) + "' is not one");
  if (!stepper->rigidConstraints && mech && !mech->rigidConstraints().empty())
    throw std::invalid_argument("solver " + std::string(1, stepper->letter) + " (" +
                                std::string(stepper->name) +
                                ") cannot step rigid constraints (it has no Jacobian of their "
                                "force); system '" +
                                std::string(made.system->name()) + "' has " +
                                std::to_string(mech->rigidConstraints().list().size()) +
                                " of them: use solver r, a, t, e or v");
  if (camera) *camera = made.camera;
  return Simulation(std::move(made.system), std::move(solver), opts.h);
}

}  // namespace a3::app
