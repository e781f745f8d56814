// The same cloth as springs, springs with Provot's strain limit (by its sweeps, and held
// exactly), and Baraff and Witkin's triangles, hanging and then swinging: the largest strain at
// rest and while it swings, the sag, the cost per simulated second and the conjugate-gradient
// iterations implicit Euler's solve takes per step (where the cost goes), as a Markdown table
// (docs/work-precision/cloth-models.md, quoted by docs/cloth-models.md), with the triangles' cost
// as a multiple of the springs' measured in the same run. Every model is stepped by implicit Euler
// at the same step, on one thread, the models of one size in lockstep; the cost is processor
// time. The triangles run with both preconditioners (the cloth-bw scenes take multigrid from
// n = 48 on).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "a3/parallel.h"
#include "a3/simulation.h"
#include "markdown_report.h"
#include "scene/scene_registry.h"
#include "steppers/implicit_euler.h"
#include "systems/cloth_system.h"

namespace {

using namespace a3;

struct Row {
  double strain, sag, centre, swinging, seconds;
  double hangingIterations, swingingIterations;  // CG iterations per step, mean
};

// The largest stretch of a grid edge (row and column neighbours), whatever the model.
double largestStrain(const ClothSystem& c, ConstPoints x) {
  const int n = c.n();
  const double spacing = c.params().width / (n - 1);
  double worst = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (j + 1 < n)
        worst = std::max(
            worst, (x.col(c.indexOf(i, j)) - x.col(c.indexOf(i, j + 1))).norm() / spacing - 1);
      if (i + 1 < n)
        worst = std::max(
            worst, (x.col(c.indexOf(i, j)) - x.col(c.indexOf(i + 1, j))).norm() / spacing - 1);
    }
  return worst;
}

constexpr long kChunk = 30;  // steps of one model at a time (half a simulated second)

struct Model {
  const char* name;
  ClothParams params;
  ImplicitEuler::Preconditioner preconditioner;
};

// Every model falls and hangs for `until` seconds, then swings for `swing` more (the `s` key's
// swing), all of them in lockstep: kChunk steps of each in turn, each timed on its own. The
// machine's slow spells (another program, a neighbour on the same physical core) then fall on
// every model alike, and the ratios of their costs hold where each cost alone would move by a
// third between runs; and each model's chunk runs with its own data in the caches, as it would
// alone (one step of each in turn made the smallest model pay most for the others' data).
std::vector<Row> hangAndSwing(const std::vector<Model>& models, double h, double until,
                              double swing) {
  std::vector<Simulation> sims;
  sims.reserve(models.size());
  for (const Model& m : models) {
    auto stepper = std::make_unique<ImplicitEuler>();
    stepper->setPreconditioner(m.preconditioner);
    sims.emplace_back(std::make_unique<ClothSystem>(m.params), std::move(stepper), h);
  }
  const auto cloth = [&](std::size_t k) -> ClothSystem& {
    return static_cast<ClothSystem&>(sims[k].system());
  };
  std::vector<Row> rows(models.size());
  std::vector<double> cpu(models.size(), 0.0);
  // Processor time of this (one-threaded) process: a machine shared with other work slows the
  // wall clock, not this.
  const auto step = [&](std::size_t k) {
    const std::clock_t t0 = std::clock();
    sims[k].step();
    cpu[k] += double(std::clock() - t0);
    return sims[k].stepper().lastStep().linearIterations;
  };
  const long hangingSteps = static_cast<long>(until / h + 0.5);
  for (long s = 0; s < hangingSteps; s += kChunk)
    for (std::size_t k = 0; k < sims.size(); ++k)
      for (long c = s; c < std::min(s + kChunk, hangingSteps); ++c)
        rows[k].hangingIterations += step(k) / double(hangingSteps);
  for (std::size_t k = 0; k < sims.size(); ++k) {
    const ConstPoints x = positions(cloth(k).state());
    const double top = models[k].params.origin.y();
    const int n = models[k].params.n;
    rows[k].strain = largestStrain(cloth(k), x);
    rows[k].sag = top - x.row(1).minCoeff();
    rows[k].centre = top - x(1, cloth(k).indexOf(n / 2, n / 2));
    cloth(k).swing().toggle(cloth(k).time());
  }
  const long swingSteps = static_cast<long>(swing / h + 0.5);
  for (long s = 0; s < swingSteps; s += kChunk)
    for (std::size_t k = 0; k < sims.size(); ++k)
      for (long c = s; c < std::min(s + kChunk, swingSteps); ++c) {
        rows[k].swingingIterations += step(k) / double(swingSteps);
        rows[k].swinging =
            std::max(rows[k].swinging, largestStrain(cloth(k), positions(cloth(k).state())));
      }
  for (std::size_t k = 0; k < sims.size(); ++k)
    rows[k].seconds = cpu[k] / CLOCKS_PER_SEC / (until + swing);
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The cloth models side by side: springs, springs + strain limit, triangles"};
  std::vector<int> sizes{15, 33, 64};
  double h = 1.0 / 60.0, until = 10.0, swing = 5.0;
  std::string out;
  app.add_option("--sizes", sizes, "grid sizes n");
  app.add_option("--step", h, "implicit Euler's step");
  app.add_option("--until", until, "simulated seconds of the fall (the cloth comes to rest)");
  app.add_option("--swing", swing, "simulated seconds of swinging after it");
  app.add_option("--out", out, "write the Markdown table to this file as well");
  CLI11_PARSE(app, argc, argv);
  setThreadCount(1);
  bench::MarkdownReport report;
  char line[512];
  std::snprintf(line, sizeof line,
                "# Cloth models side by side\n\nThe 2 m x 2 m, 1 kg cloth pinned at two corners: "
                "falling from horizontal and hanging for %g s, then swinging for %g s; implicit "
                "Euler at h = %g on one thread (processor time; the models of one size step in "
                "lockstep, 30 steps of each in turn, so that the machine's slow spells fall on "
                "all of them alike). Written by "
                "`build/bench/a3-cloth-models` (`make bench`).\n\n",
                until, swing, h);
  report.emit(line);
  report.emit(
      "| n | model | largest strain hanging | largest strain swinging | lowest point below pins "
      "| centre below pins | cost per simulated s | CG iterations per step, hanging / swinging "
      "|\n|---|---|---|---|---|---|---|---|\n");
  std::string ratios;
  for (const int n : sizes) {
    ClothParams springs;
    springs.n = n;
    springs.strainLimit.reset();
    ClothParams limited;
    limited.n = n;
    // The cloth-provot scene's cloth, as the scene registry builds it at size n.
    const ClothParams provot = *findScene("cloth-provot")->spec({n}).system.get_if<ClothParams>();
    ClothParams triangles = withTriangles(ClothParams{});
    triangles.n = n;
    const ClothParams stiff = withSpringsAsStiffAs(springs, *triangles.triangles);
    using Pre = ImplicitEuler::Preconditioner;
    // The models in row order, named for the cost ratios below.
    enum : std::size_t {
      kSprings,
      kLimited,
      kProvot,
      kStiffJacobi,
      kStiffMultigrid,
      kTrianglesJacobi,
      kTrianglesMultigrid,
      kModels
    };
    const std::vector<Model> models = {
        {"springs", springs, Pre::kBlockJacobi},
        {"springs + strain limit (cloth)", limited, Pre::kBlockJacobi},
        {"springs + exact strain limit (cloth-provot)", provot, Pre::kBlockJacobi},
        {"springs as stiff as the triangles, block Jacobi", stiff, Pre::kBlockJacobi},
        {"springs as stiff as the triangles, multigrid", stiff, Pre::kMultigrid},
        {"triangles (cloth-bw below n = 48), block Jacobi", triangles, Pre::kBlockJacobi},
        {"triangles (cloth-bw from n = 48), multigrid", triangles, Pre::kMultigrid}};
    if (models.size() != kModels) throw std::logic_error("a3-cloth-models: a model unnamed");
    const std::vector<Row> rows = hangAndSwing(models, h, until, swing);
    const auto cost = [&](std::size_t k) { return rows[k].seconds; };
    for (std::size_t k = 0; k < models.size(); ++k) {
      const Row& r = rows[k];
      std::snprintf(line, sizeof line,
                    "| %d | %s | %.1f%% | %.1f%% | %.3f | %.3f | %.4f s | %.1f / %.1f |\n", n,
                    models[k].name, 100 * r.strain, 100 * r.swinging, r.sag, r.centre, r.seconds,
                    r.hangingIterations, r.swingingIterations);
      report.emit(line);
    }
    // The equally stiff springs with their cheaper preconditioner.
    const double stiffSprings = std::min(cost(kStiffJacobi), cost(kStiffMultigrid));
    std::snprintf(
        line, sizeof line,
        "- n = %d: a triangle step costs %.2f times the plain springs', %.2f times the "
        "default cloth's (springs + strain limit) and %.2f times the equally stiff "
        "springs' (with the cheaper of their preconditioners) with block Jacobi; "
        "%.2f, %.2f and %.2f with multigrid\n",
        n, cost(kTrianglesJacobi) / cost(kSprings), cost(kTrianglesJacobi) / cost(kLimited),
        cost(kTrianglesJacobi) / stiffSprings, cost(kTrianglesMultigrid) / cost(kSprings),
        cost(kTrianglesMultigrid) / cost(kLimited), cost(kTrianglesMultigrid) / stiffSprings);
    ratios += line;
  }
  report.emit("\n" + ratios);
  if (!report.write(out, "a3-cloth-models")) return 1;
  return 0;
}
