// stability_limits: for every registered solver, the largest step h at which it keeps the
// default cloth (at n = 15, 32 and 64), the first cloth of this project and the stiff cloth
// (the first cloth's spring constants x100) stable for 20 simulated seconds, swinging from
// t = 2 s to 10 s, found by bisection on log h; then the same for the built-in scenes with
// rigid constraints (the rope, the chain of rods, the pendulums, the bead), every solver that
// steps them, and the scenes of cloth in contact with itself (the heap, over 10 s), the
// explicit solvers; with --triangles-only, instead, the scenes of triangle cloth (cloth-bw,
// flag-bw, drape-bw, over 10 s), the explicit solvers. Prints Markdown tables.
//
// A run at h is *stable* when, for ceil(T / h) steps,
//   1. the core's divergence check never fires (every state entry finite and below 1e6),
//   2. the solver never reports an unconverged step (CG residual, RK45 tolerance), and
//      (on a constrained scene: no rod or wire violated by more than a tenth of its length),
//   3. no spring (no triangle, along u or v) ever stretches beyond the strain limit (default 1:
//      twice its rest length; an accurate run (RK45, tol 1e-6) of the default cloth peaks at
//      0.38, the stiff cloth at 0.01),
// so a run that is still finite but has torn the cloth apart counts as unstable. Bisection
// assumes that stability is monotone in h (true for these linear-stability limits; runs near
// the limit may flip once or twice, so treat the last digit with care).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "forces/springs.h"
#include "forces/triangle_stretch_shear.h"
#include "scene/scene_registry.h"
#include "systems/cloth_system.h"

namespace {

using namespace a3;

struct Settings {
  double duration = 20.0;
  double strainLimit = 1.0;
  long maxSteps = 2000000;  // per trial: smaller steps than duration / maxSteps are not tried
  double maxStep = 2.0;     // larger steps are not tried
  int bisections = 8;       // each halves the bracket in log h
};

/// Which cloth a trial runs.
struct Cloth {
  enum Kind { kDefault, kClassic, kStiff } kind;
  int n = 15;
};

ClothParams cloth(Cloth c) {
  ClothParams p = c.kind == Cloth::kDefault ? ClothParams{} : ClothParams::classic();
  p.n = c.n;
  if (c.kind == Cloth::kStiff) {
    p.kStructural *= 100;
    p.kShear *= 100;
    p.kFlex *= 100;
  }
  return p;
}

/// Builds the system of one trial.
using Maker = std::function<std::unique_ptr<MechanicalSystem>()>;

Maker maker(Cloth c) {
  return [c] { return std::make_unique<ClothSystem>(cloth(c)); };
}

/// The built-in scene `name`'s system.
Maker maker(const char* name) {
  return [name]() -> std::unique_ptr<MechanicalSystem> {
    Scene scene = findScene(name)->make(SceneOptions{});
    return std::unique_ptr<MechanicalSystem>(
        dynamic_cast<MechanicalSystem*>(scene.system.release()));
  };
}

/// The largest spring strain, or on a cloth of triangles their largest strain along u or v
/// (0 without either).
double maxStrain(const MechanicalSystem& sys) {
  const Springs* s = sys.find<Springs>();
  const ConstPoints x = positions(sys.state());
  double worst = 0.0;
  if (!s) {
    const TriangleStretchShear* t = sys.find<TriangleStretchShear>();
    for (int k = 0; t && k < t->size(); ++k) {
      const Eigen::Vector3d strain = t->strains(x, k);
      worst = std::max({worst, strain[0], strain[1]});
    }
    return worst;
  }
  for (int k = 0; k < s->size(); ++k) {
    const double len = (x.col(s->first(k)) - x.col(s->second(k))).norm();
    worst = std::max(worst, (len - s->restLength(k)) / s->restLength(k));
  }
  return worst;
}

struct Trial {
  bool stable = true;
  std::string why;
  double strain = 0.0;
  long steps = 0;
  // per step: linear iterations (implicit) or sub-steps (adaptive)
  int minInner = 1 << 30, maxInner = 0;
  double sumInner = 0;
  long rejections = 0;
};

Trial run(const Maker& make, char letter, double h, const Settings& s) {
  std::unique_ptr<MechanicalSystem> owned = make();
  MechanicalSystem& sys = *owned;
  Simulation sim(std::move(owned), findStepper(letter)->make(), h);
  const long steps = static_cast<long>(std::ceil(s.duration / h - 1e-9));
  Trial t;
  const long swingOn = std::lround(2.0 / h), swingOff = std::lround(10.0 / h);
  for (long k = 0; k < steps; ++k) {
    if (k == swingOn || k == swingOff) sys.swing().toggle(sys.time());
    if (!sim.step()) {
      t.stable = false;
      t.why = *sim.divergence();
      break;
    }
    if (sim.warning()) {
      t.stable = false;
      t.why = *sim.warning();
      break;
    }
    const StepStats& st = sim.stepper().lastStep();
    const int inner = letter == 'i' ? st.linearIterations : st.substeps;
    t.minInner = std::min(t.minInner, inner);
    t.maxInner = std::max(t.maxInner, inner);
    t.sumInner += inner;
    t.rejections += st.rejections;
    t.strain = std::max(t.strain, maxStrain(sys));
    if (t.strain > s.strainLimit) {
      t.stable = false;
      t.why = "strain " + std::to_string(t.strain) + " above the limit";
      break;
    }
    ++t.steps;
  }
  return t;
}

struct Limit {
  double h = 0;             // largest stable step found
  bool belowRange = false;  // not even the smallest step tried was stable
  bool aboveRange = false;  // the largest step tried was stable
};

Limit search(const Maker& c, char letter, const Settings& s) {
  const double smallest = s.duration / static_cast<double>(s.maxSteps);
  double lo = 0, hi = 0;
  double h = std::clamp(findStepper(letter)->defaultStep, smallest, s.maxStep);
  if (run(c, letter, h, s).stable) {
    lo = h;
    while (true) {
      if (lo >= s.maxStep) return {lo, false, true};
      h = std::min(2 * lo, s.maxStep);
      if (!run(c, letter, h, s).stable) {
        hi = h;
        break;
      }
      lo = h;
    }
  } else {
    hi = h;
    while (true) {
      if (hi <= smallest) return {smallest, true, false};
      h = std::max(hi / 2, smallest);
      if (run(c, letter, h, s).stable) {
        lo = h;
        break;
      }
      hi = h;
    }
  }
  for (int k = 0; k < s.bisections; ++k) {
    const double mid = std::sqrt(lo * hi);
    (run(c, letter, mid, s).stable ? lo : hi) = mid;
  }
  return {lo, false, false};
}

std::string format(const Limit& l, const Settings& s) {
  char buf[64];
  if (l.belowRange)
    std::snprintf(buf, sizeof buf, "< %.2g (not searched)", l.h);
  else if (l.aboveRange)
    std::snprintf(buf, sizeof buf, ">= %.3g (largest tried)", s.maxStep);
  else
    std::snprintf(buf, sizeof buf, "%.3g", l.h);
  return buf;
}

const char* sampleSolution(char letter) {
  switch (letter) {
    case 'e':
      return "lost at 0.04 and at 0.005";
    case 't':
      return "lost at 0.04";
    default:
      return "-";
  }
}

/// A table of built-in scenes under the explicit solvers among `solvers` (e, t, r, v), over
/// s.duration, headed by `title`.
void explicitSceneTable(const char* title, const std::vector<const char*>& scenes,
                        const std::string& solvers, const Settings& s) {
  std::printf("\n%s, over %g s:\n\n| solver |", title, s.duration);
  for (const char* name : scenes) std::printf(" %s |", name);
  std::printf("\n|---|");
  for (std::size_t k = 0; k < scenes.size(); ++k) std::printf("---|");
  std::printf("\n");
  for (char c : solvers) {
    if (std::string("etrv").find(c) == std::string::npos) continue;
    std::printf("| %c %s |", c, std::string(findStepper(c)->name).c_str());
    for (const char* name : scenes) {
      std::printf(" %s |", format(search(maker(name), c, s), s).c_str());
      std::fflush(stdout);
    }
    std::printf("\n");
  }
}

/// The cloths' table: every solver, the default cloth at three sizes, the first and the stiff.
void clothTable(const std::string& solvers, const Settings& s) {
  std::printf(
      "| solver | default cloth 15 x 15 | 32 x 32 | 64 x 64 | first cloth 15 x 15 | stiff "
      "cloth 15 x 15 | sample solution, 15 x 15 |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (char c : solvers) {
    const StepperInfo* info = findStepper(c);
    std::printf("| %c %s |", c, std::string(info->name).c_str());
    for (const Cloth cl :
         {Cloth{Cloth::kDefault, 15}, Cloth{Cloth::kDefault, 32}, Cloth{Cloth::kDefault, 64},
          Cloth{Cloth::kClassic, 15}, Cloth{Cloth::kStiff, 15}}) {
      // The larger grids only for the solvers the assignment asks about.
      const bool wanted = cl.n == 15 || std::string("etrv").find(c) != std::string::npos;
      std::printf(" %s |", wanted ? format(search(maker(cl), c, s), s).c_str() : "-");
      std::fflush(stdout);
    }
    std::printf(" %s |\n", sampleSolution(c));
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  std::string solvers;
  for (const StepperInfo& info : steppers()) solvers += info.letter;
  CLI::App app(
      "stability_limits: largest stable step of each solver on the default cloth (15, 32, 64), "
      "the first cloth and the stiff cloth");
  app.add_option("--solvers", solvers, "solver letters to test")->capture_default_str();
  app.add_option("--duration", s.duration, "simulated seconds per trial")->capture_default_str();
  app.add_option("--strain", s.strainLimit, "largest allowed spring strain")->capture_default_str();
  app.add_option("--max-steps", s.maxSteps, "most steps per trial (sets the smallest h tried)")
      ->capture_default_str();
  app.add_option("--max-step", s.maxStep, "largest h tried")->capture_default_str();
  app.add_option("--bisections", s.bisections, "halvings of the bracket in log h")
      ->capture_default_str();
  bool constrainedOnly = false;
  app.add_flag("--constrained-only", constrainedOnly, "only the scenes with rigid constraints");
  bool contactOnly = false;
  app.add_flag("--contact-only", contactOnly, "only the scenes of cloth in contact (the heap)");
  bool trianglesOnly = false;
  app.add_flag("--triangles-only", trianglesOnly,
               "only the scenes of triangle cloth (cloth-bw, flag-bw, drape-bw; an hour or more: "
               "their explicit steps are near 1e-4, the drape's with self-collision in each)");
  CLI11_PARSE(app, argc, argv);
  for (char c : solvers)
    if (!findStepper(c)) {
      std::fprintf(stderr, "stability_limits: unknown solver '%c'; expected one of %s\n", c,
                   stepperLetters().c_str());
      return 2;
    }

  const auto start = std::chrono::steady_clock::now();
  std::printf(
      "Largest stable step h (s) over %g simulated seconds, swinging from 2 s to 10 s; stable = "
      "finite, no spring torn, energy within its balance, every solve converged, "
      "strain <= %g.\n\n",
      s.duration, s.strainLimit);
  if (!constrainedOnly && !contactOnly && !trianglesOnly) clothTable(solvers, s);

  // The scenes of triangle cloth, over 10 s (the stable-step test's duration), the explicit
  // solvers; lost also when a triangle stretches beyond the strain limit along u or v. Only
  // when asked for: up to 100,000 steps a trial.
  if (trianglesOnly) {
    Settings tri = s;
    tri.duration = 10.0;
    explicitSceneTable("The scenes of triangle cloth", {"cloth-bw", "flag-bw", "drape-bw"}, solvers,
                       tri);
    return 0;
  }

  // The scenes of cloth in contact with itself, over 10 s (the stable-step test's duration for
  // scenes without rigid constraints), the explicit solvers.
  if (!constrainedOnly) {
    Settings contact = s;
    contact.duration = 10.0;
    explicitSceneTable("The scenes of cloth in contact with itself", {"heap"}, solvers, contact);
    if (contactOnly) return 0;
  }

  // The scenes with rigid constraints, under every solver that steps them.
  const char* constrained[] = {"rope", "rod-chain", "double-pendulum", "rod-pendulum", "bead"};
  std::printf("\nThe same on the scenes with rigid constraints (their default drift control):\n\n");
  std::printf("| solver |");
  for (const char* name : constrained) std::printf(" %s |", name);
  std::printf("\n|---|");
  for (std::size_t k = 0; k < std::size(constrained); ++k) std::printf("---|");
  std::printf("\n");
  for (char c : solvers) {
    const StepperInfo* info = findStepper(c);
    if (!info->rigidConstraints) continue;
    std::printf("| %c %s |", c, std::string(info->name).c_str());
    for (const char* name : constrained) {
      std::printf(" %s |", format(search(maker(name), c, s), s).c_str());
      std::fflush(stdout);
    }
    std::printf("\n");
  }

  // Inner work at the registered default step (and at a frame step for the stiff cloth).
  if (constrainedOnly) return 0;
  std::printf("\nInner work per step (min / mean / max):\n\n");
  std::printf(
      "| run | steps | inner per step | rejections | max strain |\n|---|---|---|---|---|\n");
  struct Case {
    Cloth cloth;
    char letter;
    double h;
    const char* what;
  };
  const double frame = 1.0 / 30;
  const Cloth plain{Cloth::kDefault, 15}, stiff{Cloth::kStiff, 15};
  for (const Case& k : {Case{plain, 'i', findStepper('i')->defaultStep, "CG iterations"},
                        Case{stiff, 'i', frame, "CG iterations"},
                        Case{plain, 'a', findStepper('a')->defaultStep, "RK45 sub-steps"},
                        Case{stiff, 'a', findStepper('a')->defaultStep, "RK45 sub-steps"},
                        Case{stiff, 'a', frame, "RK45 sub-steps"}}) {
    if (solvers.find(k.letter) == std::string::npos) continue;
    const Trial t = run(maker(k.cloth), k.letter, k.h, s);
    std::printf("| %c, %s cloth, h = %.4g | %ld%s | %s %d / %.1f / %d | %ld | %.4f |\n", k.letter,
                k.cloth.kind == Cloth::kStiff ? "stiff" : "default", k.h, t.steps,
                t.stable ? "" : " (unstable)", k.what, t.minInner,
                t.steps ? t.sumInner / static_cast<double>(t.steps) : 0.0, t.maxInner, t.rejections,
                t.strain);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("\n(%.0f s of wall time)\n", wall);
  return 0;
}
