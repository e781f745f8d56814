// The same cloth as springs, springs with Provot's strain limit (by its sweeps, and held
// exactly), and Baraff and Witkin's triangles, hanging and then swinging: the largest strain at
// rest and while it swings, the sag, the cost per simulated second and the conjugate-gradient
// iterations implicit Euler's solve takes per step (where the cost goes), as a Markdown table
// (docs/work-precision/cloth-models.md, quoted by docs/cloth-models.md), with the triangles' cost
// as a multiple of the springs' measured in the same run. Every model is stepped by implicit Euler
// at the same step, on one thread; the cost is processor time.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>

#include "a3/cloth_system.h"
#include "a3/implicit_euler.h"
#include "a3/parallel.h"
#include "a3/simulation.h"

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

// Falls and hangs for `until` seconds, then swings for `swing` more (the `s` key's swing).
Row hangAndSwing(const ClothParams& p, double h, double until, double swing) {
  Simulation sim(std::make_unique<ClothSystem>(p), std::make_unique<ImplicitEuler>(), h);
  auto& c = static_cast<ClothSystem&>(sim.system());
  // Processor time of this (one-threaded) process: a machine shared with other work slows the
  // wall clock, not this.
  const auto iterations = [&] { return sim.stepper().lastStep().linearIterations; };
  const long hangingSteps = static_cast<long>(until / h + 0.5);
  Row r{};
  double cpu = 0.0;
  for (long k = 0; k < hangingSteps; ++k) {
    const std::clock_t t0 = std::clock();
    sim.step();
    cpu += double(std::clock() - t0);
    r.hangingIterations += iterations() / double(hangingSteps);
  }
  {
    const ConstPoints x = positions(c.state());
    const double top = p.origin.y();
    r.strain = largestStrain(c, x);
    r.sag = top - x.row(1).minCoeff();
    r.centre = top - x(1, c.indexOf(p.n / 2, p.n / 2));
  }
  c.swing().toggle(c.time());
  const long swingSteps = static_cast<long>(swing / h + 0.5);
  for (long k = 0; k < swingSteps; ++k) {
    const std::clock_t t0 = std::clock();
    sim.step();
    cpu += double(std::clock() - t0);
    r.swingingIterations += iterations() / double(swingSteps);
    r.swinging = std::max(r.swinging, largestStrain(c, positions(c.state())));
  }
  r.seconds = cpu / CLOCKS_PER_SEC / (until + swing);
  return r;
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
  std::string text;
  auto emit = [&](const std::string& line) {
    std::fputs(line.c_str(), stdout);
    std::fflush(stdout);
    text += line;
  };
  char line[512];
  std::snprintf(line, sizeof line,
                "# Cloth models side by side\n\nThe 2 m x 2 m, 1 kg cloth pinned at two corners: "
                "falling from horizontal and hanging for %g s, then swinging for %g s; implicit "
                "Euler at h = %g on one thread (processor time). Written by "
                "`build/bench/a3-cloth-models` (`make bench`).\n\n",
                until, swing, h);
  emit(line);
  emit(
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
    ClothParams provot = limited;
    provot.strainLimit->exact = true;
    ClothParams triangles = withTriangles(ClothParams{});
    triangles.n = n;
    const std::pair<const char*, ClothParams> models[] = {
        {"springs", springs},
        {"springs + strain limit (cloth)", limited},
        {"springs + exact strain limit (cloth-provot)", provot},
        {"triangles (cloth-bw)", triangles}};
    double cost[4];
    int k = 0;
    for (const auto& [name, p] : models) {
      const Row r = hangAndSwing(p, h, until, swing);
      cost[k++] = r.seconds;
      std::snprintf(line, sizeof line,
                    "| %d | %s | %.1f%% | %.1f%% | %.3f | %.3f | %.3f s | %.1f / %.1f |\n", n, name,
                    100 * r.strain, 100 * r.swinging, r.sag, r.centre, r.seconds,
                    r.hangingIterations, r.swingingIterations);
      emit(line);
    }
    std::snprintf(line, sizeof line,
                  "- n = %d: a step of the triangles costs %.2f times the springs' and %.2f "
                  "times the strain-limited cloth's\n",
                  n, cost[3] / cost[0], cost[3] / cost[1]);
    ratios += line;
  }
  emit("\n" + ratios);
  if (!out.empty()) {
    std::FILE* f = std::fopen(out.c_str(), "w");
    if (!f || std::fputs(text.c_str(), f) < 0 || std::fclose(f) != 0) {
      std::fprintf(stderr, "a3-cloth-models: cannot write %s\n", out.c_str());
      return 1;
    }
  }
  return 0;
}
