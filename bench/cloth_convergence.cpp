// The hanging cloth's shape as the grid is refined: the same sheet (2 m x 2 m, 1 kg, held by
// two clips of 0.25 m at the corners of its top row) brought to rest at n = 9, 17, 33, 65, 129
// (spacings 1/4 to 1/64 m), as Baraff and Witkin's triangles and as the default spring cloth.
// For each n: the centre's sag below the clips, its difference from the next coarser grid, the
// ratio of successive differences (0.5: first order) and the observed order log2(1 / ratio),
// as a Markdown table (docs/work-precision/cloth-convergence.md, quoted by docs/cloth-models.md).
// The test ClothModels.HangingShapeConvergesWithTheGridForTrianglesNotForSprings checks the same
// to n = 65; the finest grid here takes minutes.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "a3/parallel.h"
#include "a3/preconditioner.h"
#include "a3/simulation.h"
#include "forces/triangle_stretch_shear.h"
#include "markdown_report.h"
#include "steppers/implicit_euler.h"
#include "systems/cloth_system.h"

namespace {

using namespace a3;

struct Rest {
  double sag;         // the centre particle below the clips
  double meanStrain;  // the triangles' mean strain along u and v (0 for springs)
  double seconds;     // simulated time to rest
};

// Implicit Euler at h = 1/30 (multigrid) until the centre's sag moves less than 1e-7 m over a
// simulated second, after at least 6 s and at most 30 s.
Rest atRest(const ClothParams& p) {
  constexpr double kStep = 1.0 / 30.0;
  constexpr int kSecond = 30;
  auto stepper = std::make_unique<ImplicitEuler>();
  stepper->setPreconditioner(Preconditioner::kMultigrid);
  Simulation sim(std::make_unique<ClothSystem>(p), std::move(stepper), kStep);
  const ClothSystem& cloth = static_cast<const ClothSystem&>(sim.system());
  const auto sag = [&] {
    return p.origin.y() - positions(cloth.state())(1, cloth.indexOf(p.n / 2, p.n / 2));
  };
  sim.advance(6 * kSecond);
  double last = sag();
  for (int s = 6; s < 30; ++s) {
    sim.advance(kSecond);
    const double now = sag();
    const bool still = std::abs(now - last) < 1e-7;
    last = now;
    if (still) break;
  }
  double mean = 0.0;
  if (const TriangleStretchShear* t = cloth.find<TriangleStretchShear>()) {
    const ConstPoints x = positions(cloth.state());
    for (int k = 0; k < t->size(); ++k) mean += t->strains(x, k).head<2>().sum();
    mean /= 2 * t->size();
  }
  return {last, mean, cloth.time()};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The hanging cloth's resting sag as the grid is refined, triangles and springs"};
  std::vector<int> sizes{9, 17, 33, 65, 129};
  double clip = 0.25;
  std::string out;
  app.add_option("--sizes", sizes, "grid sizes n, coarse to fine (each spacing half the last)");
  app.add_option("--clip", clip, "length of each corner's clip along the top row (m)");
  app.add_option("--out", out, "write the Markdown table to this file as well");
  CLI11_PARSE(app, argc, argv);
  setThreadCount(1);
  bench::MarkdownReport report;
  char line[512];
  std::snprintf(line, sizeof line,
                "# The hanging cloth's shape as the grid is refined\n\nThe 2 m x 2 m, 1 kg cloth "
                "held by two clips of %g m at the corners of its top row, brought to rest by "
                "implicit Euler at h = 1/30 (until its centre moves less than 1e-7 m in a second). "
                "Sag: the centre below the clips. Ratio: this difference over the one before "
                "(0.5 is first order); order: log2(1 / ratio). Written by "
                "`build/bench/a3-cloth-convergence` (`make bench`).\n\n",
                clip);
  report.emit(line);
  report.emit(
      "| n | spacing | triangles: sag | difference | ratio | order | mean strain | springs "
      "(default cloth): sag | difference |\n|---|---|---|---|---|---|---|---|---|\n");
  double triLast = 0, triDiff = 0, sprLast = 0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    ClothParams springs;
    springs.n = sizes[k];
    const Rest tri = atRest(clippedAtCorners(withTriangles(springs), clip));
    const Rest spr = atRest(clippedAtCorners(springs, clip));
    std::string diff = "", ratio = "", order = "", sprDiff = "";
    char cell[64];
    if (k > 0) {
      const double d = tri.sag - triLast;
      std::snprintf(cell, sizeof cell, "%.3g", d);
      diff = cell;
      if (k > 1) {
        const double r = std::abs(d) / std::abs(triDiff);
        std::snprintf(cell, sizeof cell, "%.3f", r);
        ratio = cell;
        std::snprintf(cell, sizeof cell, "%.2f", std::log2(1 / r));
        order = cell;
      }
      triDiff = d;
      std::snprintf(cell, sizeof cell, "%.3g", spr.sag - sprLast);
      sprDiff = cell;
    }
    std::snprintf(line, sizeof line,
                  "| %d | 1/%g m | %.7f m | %s | %s | %s | %.4f%% | %.5f m | %s |\n", sizes[k],
                  (sizes[k] - 1) / springs.width, tri.sag, diff.c_str(), ratio.c_str(),
                  order.c_str(), 100 * tri.meanStrain, spr.sag, sprDiff.c_str());
    report.emit(line);
    triLast = tri.sag;
    sprLast = spr.sag;
  }
  if (!report.write(out, "a3-cloth-convergence")) return 1;
  return 0;
}
