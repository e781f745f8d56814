// The same hanging cloth as springs, springs with Provot's strain limit, and Baraff and
// Witkin's triangles: the largest strain, the sag and the cost per simulated second, as a
// Markdown table (docs/cloth-models.md). Every model is stepped by implicit Euler at the same
// step, on one thread; the cost is processor time.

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
  double strain, sag, centre, seconds;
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

Row hang(const ClothParams& p, double h, double until) {
  Simulation sim(std::make_unique<ClothSystem>(p), std::make_unique<ImplicitEuler>(), h);
  // Processor time of this (one-threaded) process: a machine shared with other work slows the
  // wall clock, not this.
  const std::clock_t start = std::clock();
  sim.advance(static_cast<long>(until / h + 0.5));
  const double seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
  const auto& c = static_cast<const ClothSystem&>(sim.system());
  const ConstPoints x = positions(c.state());
  const double top = p.origin.y();
  return {largestStrain(c, x), top - x.row(1).minCoeff(), top - x(1, c.indexOf(p.n / 2, p.n / 2)),
          seconds / until};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The cloth models side by side: springs, springs + strain limit, triangles"};
  std::vector<int> sizes{15, 33};
  double h = 1.0 / 60.0, until = 10.0;
  app.add_option("--sizes", sizes, "grid sizes n");
  app.add_option("--step", h, "implicit Euler's step");
  app.add_option("--until", until, "simulated seconds (the cloth comes to rest)");
  CLI11_PARSE(app, argc, argv);
  setThreadCount(1);
  std::printf(
      "| n | model | largest strain | lowest point below pins | centre below pins | cost "
      "per simulated s |\n|---|---|---|---|---|---|\n");
  for (const int n : sizes) {
    ClothParams springs;
    springs.n = n;
    springs.strainLimit.reset();
    ClothParams limited;
    limited.n = n;
    ClothParams triangles;
    triangles.n = n;
    triangles.kStructural = triangles.kShear = triangles.kFlex = triangles.damping = 0;
    triangles.strainLimit.reset();
    triangles.triangles = ClothTriangleParams{};
    const std::pair<const char*, ClothParams> models[] = {
        {"springs", springs},
        {"springs + strain limit (cloth)", limited},
        {"triangles (cloth-bw)", triangles}};
    for (const auto& [name, p] : models) {
      const Row r = hang(p, h, until);
      std::printf("| %d | %s | %.1f%% | %.3f | %.3f | %.3f s |\n", n, name, 100 * r.strain, r.sag,
                  r.centre, r.seconds);
    }
  }
}
