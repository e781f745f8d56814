// Solver x at scale (docs/work-precision/xpbd-at-scale.md, and the tables of
// docs/cloth-models.md's XPBD section): the default cloth at n = 15 to 256 and several substep
// counts, falling from flat (0-2 s), hanging (2-5 s) and swinging (the pins from 5 s, to
// 10 s); then the heap and the drape at n = 15, 64 and 128 for 4 s. Each step is the
// stepper's step and the projections from the step's start, as a3::Simulation takes them.
// Reported: the largest strain of the structural and shear springs after every step (and, for
// the cloth, before the projections, in each phase) and the CPU time a frame of 1/60 s, one
// thread, one run each.
//
//   a3-xpbd-at-scale [--out FILE] [--quick]

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "a3/mechanical_system.h"
#include "a3/parallel.h"
#include "a3/stepper_registry.h"
#include "markdown_report.h"
#include "scene/scene_registry.h"
#include "steppers/small_steps.h"
#include "system/overlays.h"
#include "thread_clock.h"

namespace a3 {
namespace {

constexpr double kFrame = 1.0 / 60.0;
constexpr double kFallEnd = 2.0, kSwingStart = 5.0, kClothEnd = 10.0, kSceneEnd = 4.0;

using bench::fmt;
using bench::threadSeconds;

std::string percent(double strain) { return fmt(100 * strain, "%.1f%%"); }

// The largest |x_i - x_j| / r - 1 of the structural and shear springs (the strain overlay's).
double largestStrain(const MechanicalSystem& system) {
  Eigen::VectorXd stretch;
  springStretch(system, positions(system.state()), stretch);
  return stretch.size() ? stretch.maxCoeff() : 0.0;
}

struct Run {
  double after = 0.0;            // the largest after the projections, over the run
  double when = 0.0;             // the time of that step
  double before[3] = {0, 0, 0};  // the largest before them: falling, hanging, swinging
  double msPerFrame = 0.0;
};

// Steps `scene` under x with `substeps` until `end` (the pins swinging from `swingFrom`).
Run run(const std::string& scene, int n, int substeps, double end, double swingFrom) {
  SceneOptions options;
  options.clothSize = n;
  Scene made = findScene(scene)->make(options);
  ParticleSystem& system = *made.system;
  MechanicalSystem& mech = *system.mechanical();
  if (swingFrom < end) mech.swing().start(swingFrom);
  auto stepper = findStepper('x')->make();
  StepperOptions o;
  o.substeps = substeps;
  stepper->configure(o);
  Run r;
  double seconds = 0.0;
  const long steps = static_cast<long>(end / kFrame + 0.5);
  for (long k = 0; k < steps; ++k) {
    const State start = system.state();
    const double t0 = threadSeconds();
    stepper->takeStep(system, kFrame);
    const double t1 = threadSeconds();
    const double t = system.time();
    const int phase = t <= kFallEnd + 1e-9 ? 0 : t <= kSwingStart + 1e-9 ? 1 : 2;
    r.before[phase] = std::max(r.before[phase], largestStrain(mech));
    const double t2 = threadSeconds();
    system.projectStep(start, kFrame);
    seconds += (t1 - t0) + (threadSeconds() - t2);
    const double after = largestStrain(mech);
    if (after > r.after) {
      r.after = after;
      r.when = t;
    }
  }
  r.msPerFrame = 1000 * seconds / steps;
  return r;
}

}  // namespace
}  // namespace a3

int main(int argc, char** argv) {
  using namespace a3;
  CLI::App app{"Solver x at scale: the default cloth, the heap and the drape"};
  std::string out;
  bool quick = false;
  app.add_option("--out", out, "write the Markdown report to this file as well");
  app.add_flag("--quick", quick, "n = 15 and 32 only (seconds)");
  CLI11_PARSE(app, argc, argv);
  setThreadCount(1);

  std::vector<std::pair<int, int>> cloth{{15, 20}, {32, 20}};  // n, substeps
  std::vector<int> sceneSizes{15};
  if (!quick) {
    for (const auto& c : std::vector<std::pair<int, int>>{
             {64, 10}, {64, 20}, {64, 40}, {64, 80}, {128, 20}, {128, 40}, {256, 20}})
      cloth.push_back(c);
    sceneSizes = {15, 64, 128};
  }
  bench::MarkdownReport report;
  report.emit(
      "# Solver x at scale\n\nWritten by `a3-xpbd-at-scale` (`make bench`). h = 1/60; each step "
      "is x's step, then the projections from the step's start, as a run takes them. Strain: "
      "the largest |x_i - x_j| / r - 1 of the structural and shear springs. CPU time of the "
      "step and the projections a frame, one thread, one run each.\n\n"
      "## The default cloth\n\nFalling from flat (0-2 s), hanging (2-5 s), swinging (the pins "
      "from 5 s, to 10 s). The largest strain after the projections over the whole run, and "
      "in brackets before them, in each phase (SmallSteps::kWarmStart = " +
      fmt(SmallSteps::kWarmStart, "%g") +
      ").\n\n| n | substeps | fall | hanging | swinging | CPU ms a frame |\n"
      "|---|---|---|---|---|---|\n");
  for (const auto& [n, substeps] : cloth) {
    const Run r = run("cloth", n, substeps, kClothEnd, kSwingStart);
    report.emit("| " + std::to_string(n) + " | " + std::to_string(substeps) + " | " +
                percent(r.after) + " (" + percent(r.before[0]) + ") | (" + percent(r.before[1]) +
                ") | (" + percent(r.before[2]) + ") | " + fmt(r.msPerFrame, "%.3g") + " |\n");
  }
  report.emit(
      "\n## Scenes at scale\n\n4 s from the scene's start, 20 substeps: the largest strain "
      "after the projections, and the time of that step.\n\n"
      "| scene | n | largest strain | when | CPU ms a frame |\n|---|---|---|---|---|\n");
  for (const char* scene : {"heap", "drape"})
    for (int n : sceneSizes) {
      const Run r = run(scene, n, SmallSteps::kDefaultSubsteps, kSceneEnd, kSceneEnd);
      report.emit(std::string("| ") + scene + " | " + std::to_string(n) + " | " + percent(r.after) +
                  " | " + fmt(r.when, "%.2f s") + " | " + fmt(r.msPerFrame, "%.3g") + " |\n");
    }
  return report.write(out, "a3-xpbd-at-scale") ? 0 : 1;
}
