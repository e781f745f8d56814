// a3-bullet-peer: Bullet's soft-body cloth (bullet_cloth.h) beside a3's default cloth of the
// same size and mass, n × n for n = 15, 32, 64, 128, over 5 simulated seconds of the fall and
// the swing from flat: the CPU time per simulated second, the largest strain, the lowest point
// at the end and whether the run stayed finite. Bullet with its defaults (one position
// iteration) and with 10, both at h = 1/60; a3 with implicit Euler at h = 1/60 and with its
// cheapest explicit solver at 0.9 times that solver's stable step, and XPBD's small steps at
// h = 1/60. Prints and writes a
// Markdown report (docs/work-precision/bullet.md).

#include <LinearMath/btScalar.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "a3/parallel.h"
#include "a3/stepper_registry.h"
#include "bullet_cloth.h"
#include "cores.h"
#include "forces/springs.h"
#include "markdown_report.h"
#include "steppers/small_steps.h"
#include "system/divergence.h"
#include "systems/cloth_system.h"
#include "thread_clock.h"

namespace {

using a3::bench::BulletCloth;
using a3::bench::ClothShape;

constexpr double kFrame = 1.0 / 60;
constexpr int kManyIterations = 10;
constexpr double kStableShare = 0.9;  // explicit solvers run at this share of their stable step
constexpr double kRoundBudget = 60;   // CPU seconds: no further round after a longer one
constexpr double kExploded = 100;     // m from its start: 50 cloth widths
constexpr double kStableStrain = 1;   // make stability's: a stable run stretches no spring more

using a3::bench::fmt;
using a3::bench::threadSeconds;

// --- a3's explicit solvers: which one is cheapest per simulated second ----------------------

// The default cloth's largest stable steps at n = 15, 32, 64 (make stability), as measured
// before the strain limit's tethers: still stable with them, which raised them all
// (docs/stability.md); extrapolated from the raised ones, symplectic Euler's step at 128 x 128
// broke the criteria (strain 1.9 in the 5 s fall).
struct StableSteps {
  char letter;
  double h[3];
};
constexpr int kStableSizes[3] = {15, 32, 64};
constexpr StableSteps kStable[] = {{'e', {0.018, 0.0037, 0.00096}},
                                   {'t', {0.017, 0.0087, 0.0022}},
                                   {'r', {0.034, 0.011, 0.0031}},
                                   {'v', {0.082, 0.026, 0.0064}}};

// log h against log n: piecewise linear through the measured sizes, and beyond them along the
// nearest piece (from 32 to 64 the steps shrink about 4 times, faster than 1/n, as the
// dampers' overdamped modes take over).
double stableStep(const StableSteps& s, int n) {
  const int k = n > kStableSizes[1] ? 1 : 0;
  const double slope = std::log(s.h[k + 1] / s.h[k]) /
                       std::log(static_cast<double>(kStableSizes[k + 1]) / kStableSizes[k]);
  return s.h[k] * std::pow(static_cast<double>(n) / kStableSizes[k], slope);
}

// evalF calls of one step of the solver, counted on a small cloth.
double evaluationsPerStep(char letter) {
  a3::ClothParams p;
  p.n = 4;
  a3::ClothSystem sys(p);
  auto stepper = a3::findStepper(letter)->make();
  stepper->takeStep(sys, 1e-3);
  return static_cast<double>(stepper->evaluations());
}

struct Explicit {
  char letter = 0;
  double stable = 0;      // its stable step at this n
  std::string reasoning;  // what every candidate costs
};

// The explicit solver of fewest evalF calls per simulated second at 0.9 times its stable step
// (each step also projects once onto the pins and the strain limit, so the one of fewest
// steps per second is cheaper on that count too).
Explicit cheapestExplicit(int n) {
  Explicit best;
  double bestRate = HUGE_VAL;
  for (const StableSteps& s : kStable) {
    const double h = stableStep(s, n);
    const double steps = 1 / (kStableShare * h);
    const double rate = evaluationsPerStep(s.letter) * steps;
    best.reasoning += (best.reasoning.empty() ? "" : ", ") + std::string(1, s.letter) + " " +
                      fmt(rate, "%.0f") + " (stable step " + fmt(h, "%.2g") + ")";
    if (rate < bestRate) {
      bestRate = rate;
      best.letter = s.letter;
      best.stable = h;
    }
  }
  return best;
}

// --- the simulators --------------------------------------------------------------------------

// One simulator on one cloth at a fixed step.
class Run {
 public:
  virtual ~Run() = default;
  virtual void step() = 0;
  virtual ClothShape shape() const = 0;
  /// Linear-solver iterations of the last step (0 for solvers without one).
  virtual int linearIterations() const { return 0; }
  virtual bool converged() const { return true; }
  /// Links or springs.
  virtual int connections() const = 0;
};

class BulletRun final : public Run {
 public:
  BulletRun(int n, int iterations, double h) : cloth_(n, iterations), h_(h) {}
  void step() override { cloth_.step(h_); }
  ClothShape shape() const override { return cloth_.shape(); }
  int connections() const override { return cloth_.links(); }

 private:
  BulletCloth cloth_;
  double h_;
};

// a3's default cloth (the cloth scene's) at size n: each step the stepper's step, then the
// projection onto the pins and the strain limit, as a3::Simulation takes them (without the
// copy and the check it keeps to recover from a divergence).
class A3Run final : public Run {
 public:
  /// substeps: solver x's (0: its default).
  A3Run(int n, char letter, double h, int substeps = 0)
      : sys_(params(n)), stepper_(a3::findStepper(letter)->make()), h_(h) {
    a3::StepperOptions o;
    o.substeps = substeps;
    stepper_->configure(o);
    const a3::Springs& springs = *sys_.find<a3::Springs>();
    for (int s = 0; s < springs.size(); ++s)
      if (springs.kind(s) != a3::SpringKind::kFlex)
        structural_.push_back({springs.first(s), springs.second(s), springs.restLength(s)});
  }
  void step() override {
    stepper_->takeStep(sys_, h_);
    sys_.projectState(h_);
  }
  // The largest strain over the structural and shear springs.
  ClothShape shape() const override {
    const a3::ConstPoints x = a3::positions(sys_.state());
    ClothShape s;
    s.finite = x.allFinite();
    s.lowest = x.row(1).minCoeff();
    for (int k = 0; k < x.cols(); ++k)
      s.farthest = std::max(s.farthest, (x.col(k) - sys_.initialPosition(k)).norm());
    for (const Spring& k : structural_)
      s.strain = std::max(s.strain, (x.col(k.i) - x.col(k.j)).norm() / k.rest - 1);
    return s;
  }
  int linearIterations() const override { return stepper_->lastStep().linearIterations; }
  bool converged() const override { return stepper_->lastStep().converged; }
  int connections() const override { return sys_.find<a3::Springs>()->size(); }

 private:
  static a3::ClothParams params(int n) {
    a3::ClothParams p;
    p.n = n;
    return p;
  }
  struct Spring {
    int i, j;
    double rest;
  };
  a3::ClothSystem sys_;
  std::unique_ptr<a3::TimeStepper> stepper_;
  double h_;
  std::vector<Spring> structural_;
};

// --- measuring -------------------------------------------------------------------------------

struct Method {
  std::string name;
  double h;
  long steps;
  std::function<std::unique_ptr<Run>()> make;
};

struct Result {
  double cost = HUGE_VAL;  // CPU seconds per simulated second, the least over the rounds
  double strain = 0;       // the largest after any step
  double farthest = 0;     // the largest after any step
  bool finite = true;      // after every step
  double lostAt = -1;      // the time of the first step that was not finite
  double lowest = 0;       // at the end
  double linear = 0;       // linear-solver iterations per step, mean
  long unconverged = 0;    // steps whose linear solve did not converge
  int connections = 0;     // links or springs
};

// Runs m from the start and returns its CPU seconds per simulated second (building the cloth
// is not timed). With `look`, also looks at the cloth after every step, outside the clock.
double run(const Method& m, Result& r, bool look) {
  auto sim = m.make();
  double seconds = 0;
  long linear = 0;
  for (long k = 0; k < m.steps; ++k) {
    const double t0 = threadSeconds();
    sim->step();
    seconds += threadSeconds() - t0;
    if (!look) continue;
    const ClothShape s = sim->shape();
    r.strain = std::max(r.strain, s.strain);
    r.farthest = std::max(r.farthest, s.farthest);
    if (!s.finite && r.finite) r.lostAt = (k + 1) * m.h;
    r.finite = r.finite && s.finite;
    r.lowest = s.lowest;
    linear += sim->linearIterations();
    if (!sim->converged()) ++r.unconverged;
  }
  if (look) {
    r.linear = static_cast<double>(linear) / m.steps;
    r.connections = sim->connections();
  }
  return seconds / (m.steps * m.h);
}

// Three decimals below 1 in magnitude, else three significant digits.
std::string number(double v) {
  if (!std::isfinite(v)) return "-";
  const double a = std::abs(v);
  return fmt(v, a < 1 ? "%.3f" : a < 100 ? "%#.3g" : "%.3g");
}

bool exploded(const Result& r) { return !r.finite || r.farthest > kExploded; }
bool torn(const Result& r) { return r.strain + 1 > a3::kTornStretch; }

std::string verdict(const Result& r) {
  if (!r.finite) return "**exploded**: not finite from t = " + fmt(r.lostAt) + " s";
  if (exploded(r)) return "**exploded**: a node " + fmt(r.farthest) + " m from its start";
  if (torn(r)) return "**torn**: a link " + fmt(r.strain + 1) + " times its rest length";
  return "held";
}

// Milliseconds: three significant digits, whole ones from 100 on.
std::string milliseconds(double seconds) {
  const double ms = 1e3 * seconds;
  return fmt(ms, ms < 100 ? "%#.3g" : "%.0f");
}

// The largest strain and, when the cloth did not hold, what became of it.
std::string strainAndState(const Result& r) {
  return number(r.strain) + (exploded(r) ? " (exploded)" : torn(r) ? " (torn)" : "");
}

// The settings the header text names, read from the objects that use them.
std::string bulletSettings() {
  const BulletCloth probe(2, 1);
  const btSoftBody& b = probe.body();
  const btSoftBody::Material& m = *b.m_materials[0];
  const btSoftBody::Config& c = b.m_cfg;
  return "material kLST = " + fmt(m.m_kLST, "%g") + " (kAST = " + fmt(m.m_kAST, "%g") +
         ", kVST = " + fmt(m.m_kVST, "%g") + "), kDP = " + fmt(c.kDP, "%g") +
         " (damping), kDG = " + fmt(c.kDG, "%g") + ", kLF = " + fmt(c.kLF, "%g") +
         " (aerodynamics), viterations = " + std::to_string(c.viterations) +
         ", diterations = " + std::to_string(c.diterations) +
         ", collisions = " + std::to_string(c.collisions);
}

std::string a3Settings() {
  const a3::ClothParams p;
  return "springs k = " + fmt(p.kStructural, "%g") + ", " + fmt(p.kShear, "%g") + ", " +
         fmt(p.kFlex, "%g") +
         " (structural, shear, flex) with dampers c = " + fmt(p.damping, "%g") + " k, drag " +
         fmt(p.drag, "%g") + " in total, " +
         (p.strainLimit ? "Provot's " + fmt(100 * p.strainLimit->max, "%g") +
                              "% strain limit on the structural and shear springs (at most " +
                              std::to_string(p.strainLimit->iterations) + " Jacobi sweeps a step)"
                        : std::string("no strain limit"));
}

// --- equal strain: each simulator swept over its iterations or substeps ---------------------

constexpr int kBulletIterations[] = {1, 2, 5, 10, 20, 50};
constexpr int kSubsteps[] = {5, 10, 20, 40, 80};
constexpr double kStrainGoals[] = {0.05, 0.10};

struct SweepPoint {
  int setting;  // Bullet's piterations or x's substeps
  Result r;
};

// One run of every setting (the first round of `run`: it looks at the cloth after every step).
std::vector<SweepPoint> sweep(const std::vector<int>& settings,
                              const std::function<Method(int)>& method) {
  std::vector<SweepPoint> out;
  for (int setting : settings) {
    SweepPoint p{setting, {}};
    p.r.cost = run(method(setting), p.r, true);
    out.push_back(p);
    std::cout << "  " << method(setting).name << ": " << milliseconds(p.r.cost)
              << " ms per simulated s, largest strain " << number(p.r.strain) << "\n"
              << std::flush;
  }
  return out;
}

// The cheapest point held to `goal`, or nullptr.
const SweepPoint* cheapest(const std::vector<SweepPoint>& points, double goal) {
  const SweepPoint* best = nullptr;
  for (const SweepPoint& p : points)
    if (!exploded(p.r) && p.r.strain <= goal && (!best || p.r.cost < best->r.cost)) best = &p;
  return best;
}

std::string reached(const SweepPoint* p, const char* unit) {
  if (!p) return "never";
  return milliseconds(p->r.cost) + " (" + std::to_string(p->setting) + " " + unit + ")";
}

// Bullet over its position iterations and a3's x over its substeps at h = 1/60: for each n, the
// least CPU time per simulated second at which each keeps the largest strain within each goal.
std::string equalStrain(const std::vector<int>& sizes, double duration) {
  const long frames = std::lround(duration / kFrame);
  std::ostringstream all, goals;
  all << "| n | simulator | setting | CPU ms per simulated s | largest strain |\n"
         "|---|---|---|---|---|\n";
  goals
      << "| n | strain at most | Bullet: least ms per simulated s (piterations) | a3 `x`: least ms "
         "per simulated s (substeps) | a3 / Bullet | goal: a3 at most half |\n"
         "|---|---|---|---|---|---|\n";
  for (int n : sizes) {
    std::cout << "equal strain, n = " << n << "\n";
    const std::vector<int> iterations(std::begin(kBulletIterations), std::end(kBulletIterations));
    const std::vector<int> substeps(std::begin(kSubsteps), std::end(kSubsteps));
    const auto bullet = sweep(iterations, [n, frames](int it) {
      return Method{"Bullet, " + std::to_string(it) + " iterations", kFrame, frames,
                    [n, it] { return std::make_unique<BulletRun>(n, it, kFrame); }};
    });
    const auto xpbd = sweep(substeps, [n, frames](int sub) {
      return Method{"a3 `x`, " + std::to_string(sub) + " substeps", kFrame, frames,
                    [n, sub] { return std::make_unique<A3Run>(n, 'x', kFrame, sub); }};
    });
    for (const SweepPoint& p : bullet)
      all << "| " << n << " | Bullet | " << p.setting << " iterations | " << milliseconds(p.r.cost)
          << " | " << strainAndState(p.r) << " |\n";
    for (const SweepPoint& p : xpbd)
      all << "| " << n << " | a3 `x` | " << p.setting << " substeps | " << milliseconds(p.r.cost)
          << " | " << strainAndState(p.r) << " |\n";
    for (double goal : kStrainGoals) {
      const SweepPoint* b = cheapest(bullet, goal);
      const SweepPoint* a = cheapest(xpbd, goal);
      goals << "| " << n << " | " << fmt(100 * goal, "%g") << "% | " << reached(b, "iterations")
            << " | " << reached(a, "substeps") << " | "
            << (a && b ? fmt(a->r.cost / b->r.cost, "%.2f") : "-") << " | "
            << (!b                                  ? "(Bullet never)"
                : a && a->r.cost <= 0.5 * b->r.cost ? "met"
                                                    : "**not met**")
            << " |\n";
    }
  }
  return "\n## At equal strain\n\nEach simulator swept over its own effort, one run of "
         "each setting over the same " +
         fmt(duration, "%g") +
         " s from flat, at h = 1/60, on one thread: Bullet's position iterations "
         "(piterations) and a3's XPBD substeps (solver `x`; everything else at its defaults). "
         "Largest strain as in the table above (for a3 now the structural and shear springs). "
         "For each n and each strain goal, the least CPU time per simulated second of a "
         "setting that kept the largest strain within the goal (\"never\": no setting did). "
         "The goal: a3 at most half of Bullet's wherever Bullet reaches the goal.\n\n" +
         goals.str() + "\nEvery run:\n\n" + all.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Bullet's soft-body cloth beside a3's default cloth of the same size and mass; prints and "
      "writes a Markdown report"};
  std::string out;
  bool quick = false;
  int rounds = 5;
  app.add_option("--out", out, "Markdown file to write");
  app.add_flag("--quick", quick, "n = 15 and 32 over 1 s: a smoke check");
  app.add_option("--rounds", rounds, "timed runs of every simulator at most (the least counts)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  const std::vector<int> sizes =
      quick ? std::vector<int>{15, 32} : std::vector<int>{15, 32, 64, 128};
  const double duration = quick ? 1.0 : 5.0;
  const long frames = std::lround(duration / kFrame);

  // One thread for a3 (Bullet's soft bodies are serial too), every run on the same core.
  a3::setThreadCount(1);
  const a3::bench::PinnedToCore pin(a3::bench::allowedCores().front());

  std::ostringstream table, goal, notes;
  table << "| n | simulator | h (s) | steps | CPU ms per simulated s | / Bullet default | "
           "largest strain | lowest y at "
        << fmt(duration, "%g")
        << " s | farthest from start (m) | finite | verdict |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|\n";
  goal << "| n | a3 `i` / Bullet default | a3 `i` / Bullet 10 iterations | a3 explicit / Bullet "
          "default | largest strain: Bullet default | Bullet 10 iterations | a3 `i` | cost: a3 "
          "`i` at most Bullet default's | strain: a3 `i` held, below Bullet default's | a3 `x` / "
          "Bullet default | largest strain: a3 `x` |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int n : sizes) {
    const Explicit ex = cheapestExplicit(n);
    const long explicitSteps = static_cast<long>(std::ceil(duration / (kStableShare * ex.stable)));
    const double explicitStep = duration / explicitSteps;
    const std::vector<Method> methods = {
        {"Bullet, default (1 iteration)", kFrame, frames,
         [n] { return std::make_unique<BulletRun>(n, 1, kFrame); }},
        {"Bullet, 10 iterations", kFrame, frames,
         [n] { return std::make_unique<BulletRun>(n, kManyIterations, kFrame); }},
        {"a3 `i` ImplicitEuler", kFrame, frames,
         [n] { return std::make_unique<A3Run>(n, 'i', kFrame); }},
        {"a3 `" + std::string(1, ex.letter) + "` " + std::string(a3::findStepper(ex.letter)->name),
         explicitStep, explicitSteps,
         [n, ex, explicitStep] { return std::make_unique<A3Run>(n, ex.letter, explicitStep); }},
        {"a3 `x` XPBD, " + std::to_string(a3::SmallSteps::kDefaultSubsteps) + " substeps", kFrame,
         frames, [n] { return std::make_unique<A3Run>(n, 'x', kFrame); }},
    };
    // Every simulator in turn, the order rotating from round to round, so that a change in
    // the machine's speed reaches each alike; the first round also looks at the cloths.
    std::vector<Result> results(methods.size());
    int done = 0;
    double longest = 0;
    for (double roundSeconds = 0; done < rounds && roundSeconds < kRoundBudget; ++done) {
      const double t0 = threadSeconds();
      for (size_t j = 0; j < methods.size(); ++j) {
        const size_t k = (j + done) % methods.size();
        const double cost = run(methods[k], results[k], done == 0);
        results[k].cost = std::min(results[k].cost, cost);
        longest = std::max(longest, cost * duration);
      }
      roundSeconds = threadSeconds() - t0;
    }

    const double bullet = results[0].cost;
    std::ostringstream rows;
    for (size_t k = 0; k < methods.size(); ++k) {
      const Method& m = methods[k];
      const Result& r = results[k];
      rows << "| " << n << " | " << m.name << " | " << fmt(m.h, "%.4g") << " | " << m.steps << " | "
           << milliseconds(r.cost) << " | " << fmt(r.cost / bullet, "%.2f") << " | "
           << number(r.strain) << " | " << number(r.lowest) << " | " << number(r.farthest) << " | "
           << (r.finite ? "yes" : "**no**") << " | " << verdict(r) << " |\n";
    }
    table << rows.str();
    std::cout << rows.str() << std::flush;

    const Result &plain = results[0], &many = results[1], &implicit = results[2],
                 &fastest = results[3], &xpbd = results[4];
    goal << "| " << n << " | " << fmt(implicit.cost / plain.cost, "%.2f") << " | "
         << fmt(implicit.cost / many.cost, "%.2f") << " | "
         << fmt(fastest.cost / plain.cost, "%.2f") << " | " << strainAndState(plain) << " | "
         << strainAndState(many) << " | " << strainAndState(implicit) << " | "
         << (implicit.cost <= plain.cost ? "met" : "**not met**") << " | "
         << (!exploded(implicit) && !torn(implicit) && implicit.strain < plain.strain
                 ? "met"
                 : "**not met**")
         << " | " << fmt(xpbd.cost / plain.cost, "%.2f") << " | " << strainAndState(xpbd) << " |\n";

    const int grid = 2 * n * (n - 1), diagonal = (n - 1) * (n - 1);
    notes << "- n = " << n << ": Bullet's cloth has " << plain.connections << " links (" << grid
          << " along the grid, " << diagonal << " diagonal, " << plain.connections - grid - diagonal
          << " bending), a3's " << implicit.connections << " springs. a3's explicit solver is `"
          << ex.letter
          << "`, of fewest evalF calls per simulated second at 0.9 times its stable step"
          << (n > kStableSizes[2] ? " (the steps extrapolated from n = 32 and 64)" : "")
          << "; evalF calls per simulated second: " << ex.reasoning << ". Its run "
          << (fastest.finite && fastest.strain <= kStableStrain
                  ? "kept to `make stability`'s criteria (finite, strain <= 1)"
                  : "**broke** `make stability`'s criteria (finite, strain <= 1): its step is "
                    "beyond the stable one, at which it would cost more")
          << ". Implicit Euler's CG: " << fmt(implicit.linear, "%.1f") << " iterations per step, "
          << implicit.unconverged << " unconverged steps. " << done
          << (done == 1 ? " round" : " rounds") << " (the longest run " << fmt(longest, "%.2g")
          << " s of CPU).\n";
  }
  std::cout << "\n" << goal.str() << "\n" << notes.str();
  const std::string equal = quick ? std::string() : equalStrain(sizes, duration);

  if (!out.empty()) {
    std::ofstream f(out);
    f << "# Bullet's cloth beside a3's\n\nMeasured by `a3-bullet-peer` in one run (Release "
         "build). The same cloth in both: n x n particles (nodes) over a square of side 2, flat "
         "at height y = 1 at t = 0, the two corners of row 0 pinned, total mass 1, gravity 9.8, "
         "falling and swinging over T = "
      << fmt(duration, "%g")
      << " s of simulated time.\n\n"
         "- **Bullet** "
      << btGetVersion() / 100 << "." << btGetVersion() % 100
      << " (Debian's libbullet-dev as packaged: single precision): a "
         "btSoftRigidDynamicsWorld with gravity -9.8 (the world's and the soft bodies'), the "
         "cloth from btSoftBodyHelpers::CreatePatch (links along the grid and one diagonal per "
         "cell) with generateBendingConstraints(2), setTotalMass(1) (1/n^2 per node, as a3's "
         "particles) and the two corners fixed (mass 0), stepped by stepSimulation(1/60, 0) "
         "(one step of exactly 1/60 s per call). Bullet's defaults otherwise: "
      << bulletSettings()
      << " (off: there is nothing to collide with, and a3's cloth does not collide with "
         "itself), and piterations = 1 (*default*) or "
      << kManyIterations
      << ".\n"
         "- **a3**: the `cloth` scene's cloth (a3::ClothParams defaults, n = N): "
      << a3Settings()
      << ", on one thread (a3::setThreadCount(1)). Implicit Euler `i` at h = 1/60, and "
         "the explicit solver of fewest evalF calls per simulated second at 0.9 times its "
         "largest stable step (`make stability`'s at n = 15, 32, 64; at 128 extrapolated along "
         "the trend from 32 to 64, where the steps shrink about 4 times; see the notes), with "
         "the step cut to end at exactly "
      << fmt(duration, "%g")
      << " s; and the position-based solver `x` (XPBD in small steps) at h = 1/60 with its "
         "default substeps.\n\n"
         "Cost: CPU time of the thread that runs both (each simulator is serial) per "
         "simulated second, the least over up to "
      << rounds
      << " rounds; in a round every simulator runs once from the start, in turn (the order "
         "rotating), all on one core, so that a change in the machine's speed reaches each "
         "alike; no round follows one that took over "
      << fmt(kRoundBudget, "%g")
      << " s of CPU (the notes say how many ran). Building the cloths is not timed. The first "
         "round also looks at the cloth after every step, outside the clock. Largest strain: "
         "|d|/r - 1 over every step and, for Bullet, every link (along the grid, diagonal, "
         "bending), for a3 every structural spring. Lowest y: a cloth whose links keep their "
         "length hangs down to about y = -1. Finite: every coordinate finite after every step. "
         "Verdict: *exploded* when a node went farther than "
      << fmt(kExploded, "%g")
      << " m (50 cloth widths) from its start or a coordinate was not finite, *torn* when a "
         "link or spring stretched beyond "
      << fmt(a3::kTornStretch, "%g")
      << " times its rest length (a3's divergence criterion, a3/divergence.h), else *held*.\n\n"
      << table.str() << "\n## Goal\n\na3's implicit Euler at most as expensive as Bullet's "
      << "default at every n, with strain that stays bounded where Bullet's does not (ratios "
         "of CPU time per simulated second, from the table above).\n\n"
      << goal.str() << "\n## Notes\n\n"
      << notes.str() << equal;
    std::cout << "wrote " << out << "\n";
  }
  return 0;
}
