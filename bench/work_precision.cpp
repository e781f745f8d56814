// What accuracy costs in time: every registered stepper and two Boost.Odeint peers on the same
// systems, error at a fixed time T against a reference, against CPU seconds per simulated
// second. Writes a CSV, a Markdown report (tables, answers, the reference's own accuracy),
// gnuplot scripts, and (with --png) one log-log figure per system.

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "a3/parallel.h"
#include "a3/stepper_registry.h"
#include "constraints/rigid_constraints.h"
#include "steppers/tolerance_control.h"
#include "system/divergence.h"
#include "systems/chain_system.h"
#include "systems/cloth_system.h"
#include "systems/constrained_systems.h"
#include "systems/pendulum_system.h"
#include "systems/simple_system.h"
#include "thread_clock.h"
#include "unit_cloth.h"

namespace odeint = boost::numeric::odeint;

namespace {

using a3::State;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// The systems and how they are measured.

struct Case {
  std::string name;         // CSV key and file stem
  std::string description;  // for the report
  std::function<std::unique_ptr<a3::ParticleSystem>()> make;
  double T;            // simulated interval
  bool rigid = false;  // holds rigid constraints: the report adds their drift
};

std::vector<Case> allCases() {
  auto cloth = [](int n) {
    return [n]() -> std::unique_ptr<a3::ParticleSystem> { return a3::bench::unitCloth(n); };
  };
  return {
      {"simple", "one particle, f(X) = (-y, x, 0); error against the exact rotation",
       [] { return std::make_unique<a3::SimpleSystem>(); }, 10.0},
      {"pendulum", "a bob on a spring (k = 100) under gravity and drag",
       [] { return std::make_unique<a3::PendulumSystem>(); }, 5.0},
      {"chain", "four particles joined by springs (k = 80), one end fixed",
       [] { return std::make_unique<a3::ChainSystem>(); }, 5.0},
      {"cloth15", "15 x 15 cloth (the assignment's), total mass 1, falling from flat", cloth(15),
       2.0},
      {"cloth64", "64 x 64 cloth, total mass 1, same springs, falling from flat", cloth(64), 1.0},
      // The scenes of rigid constraints, with their default drift control (the projection
      // after each step, which a3's steppers apply and the peers, stepping evalF alone, do
      // not).
      {"bead", "a bead on a circular wire of radius 1, released level with its centre",
       [] { return a3::makeBead(); }, 5.0, true},
      {"double-pendulum", "two rigid rods of length 1, released level with the anchor (chaotic)",
       [] { return a3::makeDoublePendulum(); }, 2.0, true},
      {"rope", "30 rigid rods of 0.05, released horizontal, falling from a fixed end",
       [] { return a3::makeRodChain(a3::RodChainParams::rope()); }, 1.0, true},
  };
}

// Positions are sampled at T k / kSamples, k = 1 … kSamples (the RMS error uses them all).
constexpr int kSamples = 10;

// Positions of every particle at every sample time, one 3×n block per sample.
using Trajectory = std::vector<Eigen::Matrix3Xd>;

// Largest particle-position error at T, and the RMS over samples and particles.
struct Errors {
  double atT = kInf;
  double rms = kInf;
};

Errors compare(const Trajectory& run, const Trajectory& ref) {
  Errors e;
  if (run.size() != ref.size()) return e;
  double sum = 0.0;
  long count = 0;
  for (size_t k = 0; k < ref.size(); ++k) {
    const Eigen::VectorXd d = (run[k] - ref[k]).colwise().norm();
    sum += d.squaredNorm();
    count += d.size();
  }
  e.atT = (run.back() - ref.back()).colwise().norm().maxCoeff();
  e.rms = std::sqrt(sum / count);
  return e;
}

using a3::bench::threadSeconds;

// ---------------------------------------------------------------------------------------------
// One run of one method at one setting.

struct Outcome {
  Trajectory samples;  // empty entries beyond a divergence
  bool diverged = false;
  long steps = 0;
  unsigned long evaluations = 0;
  std::string note;
};

struct Row {
  std::string system, solver, param;  // param: "h" or "tol"
  double value = 0;
  double T = 0;  // simulated interval
  long steps = 0;
  unsigned long evaluations = 0;
  Errors error;
  double drift = 0;  // largest |C| of the rigid constraints at the samples (0 without any)
  double secondsPerSimSecond = 0;
  bool diverged = false;
  bool skipped = false;
  std::string note;
};

// A method: runs the system from its initial state over [0, T] at a setting (h or tol).
struct Method {
  std::string name;   // solver letter for ours, "odeint-rk4" / "odeint-dopri5" for the peers
  std::string label;  // in the figures' legends
  bool byTolerance = false;
  int order = 0;  // of a fixed-step method (0: not checked)
  std::function<Outcome(a3::ParticleSystem&, double T, double setting)> run;
};

// Our steppers through the registry: takeStep and the system's projection, as Simulation does
// (the divergence check runs at the sample times, outside the timed work it would add).
Outcome runOurs(const a3::StepperInfo& info, a3::ParticleSystem& sys, double T, double setting,
                bool byTolerance) {
  Outcome out;
  auto stepper = info.make();
  if (byTolerance) dynamic_cast<a3::ToleranceControl&>(*stepper).setTolerance(setting);
  const double interval = T / kSamples;
  // By tolerance the stepper covers each sample interval in one takeStep (sub-stepping inside).
  const long perSample = byTolerance ? 1 : std::lround(interval / setting);
  const double h = byTolerance ? interval : setting;
  int unconverged = 0;
  for (int k = 1; k <= kSamples; ++k) {
    for (long s = 0; s < perSample; ++s) {
      stepper->takeStep(sys, h);
      sys.projectState();
      const a3::StepStats& st = stepper->lastStep();
      out.steps += st.substeps;
      if (!st.converged) ++unconverged;
    }
    if (a3::findDivergence(sys.state())) {
      out.diverged = true;
      break;
    }
    out.samples.push_back(sys.particlePositions(sys.state()));
  }
  out.evaluations = stepper->evaluations();
  if (unconverged > 0)
    out.note = "inner solve not converged in " + std::to_string(unconverged) + " steps";
  return out;
}

// The system as Boost.Odeint sees it: dxdt = f(x, t) through the same evalF.
struct OdeintSystem {
  const a3::ParticleSystem* sys;
  unsigned long* calls;
  void operator()(const State& x, State& dxdt, double t) const {
    ++*calls;
    sys->evalF(x, t, dxdt);
  }
};

using OdeRK4 = odeint::runge_kutta4<State, double, State, double, odeint::vector_space_algebra>;
using OdeDopri5 =
    odeint::runge_kutta_dopri5<State, double, State, double, odeint::vector_space_algebra>;
using OdeFehlberg78 =
    odeint::runge_kutta_fehlberg78<State, double, State, double, odeint::vector_space_algebra>;

Outcome runOdeintRK4(a3::ParticleSystem& sys, double T, double h) {
  Outcome out;
  OdeRK4 rk4;
  State x = sys.state();
  double t = sys.time();
  const OdeintSystem f{&sys, &out.evaluations};
  const long perSample = std::lround(T / kSamples / h);
  for (int k = 1; k <= kSamples; ++k) {
    for (long s = 0; s < perSample; ++s) {
      rk4.do_step(f, x, t, h);
      t += h;
    }
    out.steps += perSample;
    if (a3::findDivergence(x)) {
      out.diverged = true;
      break;
    }
    out.samples.push_back(sys.particlePositions(x));
  }
  return out;
}

// An adaptive odeint stepper with absolute and relative tolerance tol, integrated to each
// sample time exactly.
template <class Stepper>
Outcome runOdeintAdaptive(a3::ParticleSystem& sys, double T, double tol, double firstStep) {
  Outcome out;
  auto stepper = odeint::make_controlled(tol, tol, Stepper());
  State x = sys.state();
  const OdeintSystem f{&sys, &out.evaluations};
  double t = sys.time();
  double dt = firstStep;
  for (int k = 1; k <= kSamples; ++k) {
    const double t1 = T * k / kSamples;
    // integrate_adaptive hits t1 exactly (the last step is shortened).
    out.steps += static_cast<long>(odeint::integrate_adaptive(stepper, f, x, t, t1, dt));
    t = t1;
    if (a3::findDivergence(x)) {
      out.diverged = true;
      break;
    }
    out.samples.push_back(sys.particlePositions(x));
  }
  return out;
}

std::vector<Method> allMethods() {
  std::vector<Method> methods;
  for (const a3::StepperInfo& info : a3::steppers()) {
    Method m;
    m.name = std::string(1, info.letter);
    m.label = std::string(info.name) + " (" + m.name + ")";
    auto probe = info.make();
    m.byTolerance = dynamic_cast<a3::ToleranceControl*>(probe.get()) != nullptr;
    m.order = m.byTolerance ? 0 : probe->order();
    const bool byTol = m.byTolerance;
    m.run = [&info, byTol](a3::ParticleSystem& sys, double T, double setting) {
      return runOurs(info, sys, T, setting, byTol);
    };
    methods.push_back(std::move(m));
  }
  methods.push_back(
      {"odeint-rk4", "Boost.Odeint runge_kutta4", false, 4,
       [](a3::ParticleSystem& sys, double T, double h) { return runOdeintRK4(sys, T, h); }});
  methods.push_back({"odeint-dopri5", "Boost.Odeint runge_kutta_dopri5", true, 0,
                     [](a3::ParticleSystem& sys, double T, double tol) {
                       return runOdeintAdaptive<OdeDopri5>(sys, T, tol, T / kSamples / 100);
                     }});
  return methods;
}

// ---------------------------------------------------------------------------------------------
// Sweeps.

struct Settings {
  bool quick = false;
  bool smoke = false;
  int repeats = 3;            // timing repeats (the minimum is kept)
  double repeatBudget = 0.5;  // CPU s: no further repeat once a setting has taken this long
  double shortRun = 0.02;     // CPU s: repeat runs shorter than this in total
  double runCap = 5.0;        // CPU s: no finer setting once the next would exceed this
  int maxValues = 14;         // settings per method and system
  int ladderStride = 1;       // take every k-th value of the 1-2-5 ladder
  double referenceTol = 1e-13;
  double checkTol = 1e-12;  // a second reference: the difference is the first's accuracy
  int retimeRounds = 2;     // interleaved re-timings of every run of a system (retime)
};

// Step sizes 5, 2, 1 × 10^k below hMax, coarse to fine.
std::vector<double> stepLadder(double hMax, int stride) {
  std::vector<double> out;
  for (int e = 1; e >= -8; --e)
    for (double m : {5.0, 2.0, 1.0}) {
      const double h = m * std::pow(10.0, e);
      if (h <= hMax * (1 + 1e-12)) out.push_back(h);
    }
  std::vector<double> strided;
  for (size_t k = 0; k < out.size(); k += stride) strided.push_back(out[k]);
  return strided;
}

std::vector<double> toleranceLadder(int stride) {
  std::vector<double> out;
  for (int e = -1; e >= -12; e -= stride) out.push_back(std::pow(10.0, e));
  return out;
}

// The largest |C| of the system's rigid constraints at the sampled positions (0 without any):
// how far a run has drifted off them.
double constraintDrift(const a3::ParticleSystem& sys, const Trajectory& samples) {
  const auto* mech = dynamic_cast<const a3::MechanicalSystem*>(&sys);
  if (!mech || mech->rigidConstraints().empty()) return 0.0;
  const a3::RigidConstraints& rigid = mech->rigidConstraints();
  double worst = 0.0;
  for (const Eigen::Matrix3Xd& x : samples) {
    const Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, x.cols());
    rigid.evaluate(a3::ConstPoints(x.data(), 3, x.cols()), a3::ConstPoints(v.data(), 3, v.cols()));
    for (int k = 0; k < rigid.rows(); ++k) worst = std::max(worst, std::abs(rigid.row(k).c));
  }
  return worst;
}

Row measure(const Case& c, const Method& m, double setting, const Trajectory& ref,
            const Settings& s) {
  Row row;
  row.system = c.name;
  row.solver = m.name;
  row.param = m.byTolerance ? "tol" : "h";
  row.value = setting;
  row.T = c.T;
  double best = kInf, spent = 0.0;
  // At least `repeats` runs, more while they are short (timer and cache noise), the minimum
  // kept.
  for (int r = 0; r < s.repeats || (spent < s.shortRun && r < 1000); ++r) {
    auto sys = c.make();
    const double t0 = threadSeconds();
    Outcome out;
    try {
      out = m.run(*sys, c.T, setting);
    } catch (const std::exception& e) {
      // Steppers that need more than evalF refuse systems without it (std::invalid_argument).
      row.skipped = true;
      row.note = std::string("skipped: ") + e.what();
      return row;
    }
    const double dt = threadSeconds() - t0;
    best = std::min(best, dt);
    spent += dt;
    row.steps = out.steps;
    row.evaluations = out.evaluations;
    row.diverged = out.diverged;
    row.note = out.note;
    if (!out.diverged) {
      row.error = compare(out.samples, ref);
      row.drift = constraintDrift(*sys, out.samples);
    }
    if (out.diverged || spent > s.repeatBudget) break;
  }
  row.secondsPerSimSecond = best / c.T;
  return row;
}

// ---------------------------------------------------------------------------------------------
// Reference solutions.

Trajectory exactTrajectory(const Case& c) {
  a3::SimpleSystem simple;
  Trajectory out;
  for (int k = 1; k <= kSamples; ++k) out.push_back(simple.exact(c.T * k / kSamples));
  return out;
}

Trajectory fehlberg78(const Case& c, double tol) {
  auto sys = c.make();
  Outcome out = runOdeintAdaptive<OdeFehlberg78>(*sys, c.T, tol, c.T / kSamples / 1000);
  if (out.diverged) throw std::runtime_error("the reference diverged on " + c.name);
  return out.samples;
}

struct Reference {
  Trajectory x;
  std::string how;
  double accuracy = 0;  // estimated largest position error of x at any sample
};

double largestDifference(const Trajectory& a, const Trajectory& b) {
  double d = 0;
  for (size_t k = 0; k < a.size(); ++k) d = std::max(d, (a[k] - b[k]).colwise().norm().maxCoeff());
  return d;
}

Reference reference(const Case& c, const Settings& s) {
  Reference r;
  char buf[256];
  const Trajectory tight = fehlberg78(c, s.referenceTol);
  const Trajectory loose = fehlberg78(c, s.checkTol);
  if (c.name == "simple") {
    r.x = exactTrajectory(c);
    std::snprintf(buf, sizeof buf,
                  "exact solution (odeint runge_kutta_fehlberg78 at tol %.0e is within %.1e of "
                  "it)",
                  s.referenceTol, largestDifference(tight, r.x));
    r.accuracy = 0;
  } else {
    r.x = tight;
    r.accuracy = largestDifference(tight, loose);
    std::snprintf(buf, sizeof buf,
                  "odeint runge_kutta_fehlberg78, abs = rel tol %.0e; differs from tol %.0e by "
                  "at most %.1e",
                  s.referenceTol, s.checkTol, r.accuracy);
  }
  r.how = buf;
  return r;
}

// ---------------------------------------------------------------------------------------------
// Interleaved re-timing.

// Every run of system c (rows[first…]) once more per round, all methods in turn, the minimum
// kept. A sweep times one method's settings together, so a slow drift of the machine's speed
// (other work on it) between two methods' sweeps would show as a difference between the
// methods; interleaved rounds expose every method to the same drift.
void retime(const Case& c, const std::vector<Method>& methods, std::vector<Row>& rows, size_t first,
            const Settings& s) {
  for (int round = 0; round < s.retimeRounds; ++round)
    for (size_t k = first; k < rows.size(); ++k) {
      Row& row = rows[k];
      if (row.skipped || row.diverged) continue;
      const auto m = std::find_if(methods.begin(), methods.end(),
                                  [&](const Method& x) { return x.name == row.solver; });
      auto sys = c.make();
      const double t0 = threadSeconds();
      m->run(*sys, c.T, row.value);
      row.secondsPerSimSecond = std::min(row.secondsPerSimSecond, (threadSeconds() - t0) / c.T);
    }
}

// ---------------------------------------------------------------------------------------------
// The sweep of one method on one system.

void sweep(const Case& c, const Method& m, const Reference& ref, const Settings& s,
           std::vector<Row>& rows) {
  const std::vector<double> values =
      m.byTolerance ? toleranceLadder(s.ladderStride) : stepLadder(c.T / kSamples, s.ladderStride);
  std::vector<Row> diverged;  // diverged settings before the first stable one
  int stable = 0;
  for (size_t k = 0; k < values.size() && stable < s.maxValues; ++k) {
    Row row = measure(c, m, values[k], ref.x, s);
    if (row.skipped) {
      rows.push_back(row);
      return;
    }
    if (row.diverged && stable == 0) {
      diverged.push_back(row);
      continue;
    }
    // Keep the two coarsest-but-one diverged settings before the stable range: enough to show
    // where it starts.
    for (size_t d = diverged.size() > 2 ? diverged.size() - 2 : 0; d < diverged.size(); ++d)
      rows.push_back(diverged[d]);
    diverged.clear();
    rows.push_back(row);
    ++stable;
    const double cost = row.secondsPerSimSecond * c.T;
    const double growth =
        k + 1 < values.size() ? (m.byTolerance ? 2.5 : values[k] / values[k + 1]) : 1.0;
    // Finer than the reference's own accuracy (or rounding) tells nothing; beyond the cap, too
    // long. The smoke's order check reads the simple system's runs: there the cap does not cut
    // the ladder, so that what the check sees does not depend on the machine's speed (under
    // ASan the first setting of e alone once reached the cap).
    if (row.error.atT < std::max(1e-12, 0.1 * ref.accuracy)) break;
    if (cost * growth > s.runCap && !(s.smoke && c.name == "simple")) break;
  }
  for (size_t d = diverged.size() > 2 ? diverged.size() - 2 : 0; d < diverged.size(); ++d)
    rows.push_back(diverged[d]);
}

// ---------------------------------------------------------------------------------------------
// Output.

std::string fmt(double v, const char* f = "%.3g") {
  if (std::isinf(v)) return "inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void writeCsv(const std::string& path, const std::vector<Row>& rows) {
  std::ofstream out(path);
  out << "system,solver,param,value,steps,evalf_calls,error,rms_error,seconds_per_sim_second,"
         "diverged,constraint_drift,note\n";
  for (const Row& r : rows) {
    out << r.system << ',' << r.solver << ',' << r.param << ',' << fmt(r.value, "%.6g") << ',';
    if (r.skipped) {
      out << ",,,,,skipped,," << '"' << r.note << '"' << '\n';
      continue;
    }
    out << r.steps << ',' << r.evaluations << ',' << fmt(r.error.atT, "%.6e") << ','
        << fmt(r.error.rms, "%.6e") << ',' << fmt(r.secondsPerSimSecond, "%.6e") << ','
        << (r.diverged ? 1 : 0) << ',' << fmt(r.drift, "%.6e") << ',' << '"' << r.note << '"'
        << '\n';
  }
}

struct Answer {
  double target;
  const Row* best = nullptr;
};

bool isPeer(const std::string& solver) { return solver.rfind("odeint", 0) == 0; }

// The cheapest run reaching each target error (among a3's own steppers only, if oursOnly).
std::vector<Answer> answers(const std::string& system, const std::vector<Row>& rows,
                            bool oursOnly = false) {
  std::vector<Answer> out;
  for (double target : {1e-2, 1e-4, 1e-6, 1e-8}) {
    Answer a{target};
    for (const Row& r : rows) {
      if (r.system != system || r.skipped || r.diverged || !(r.error.atT <= target)) continue;
      if (oursOnly && isPeer(r.solver)) continue;
      if (!a.best || r.secondsPerSimSecond < a.best->secondsPerSimSecond) a.best = &r;
    }
    out.push_back(a);
  }
  return out;
}

std::string setting(const Row& r) { return r.param + " = " + fmt(r.value, "%.3g"); }

void writeMarkdown(const std::string& path, const std::vector<Case>& cases,
                   const std::vector<Reference>& refs, const std::vector<Method>& methods,
                   const std::vector<Row>& rows, const Settings& s) {
  std::ofstream out(path);
  out << "# Work-precision: what accuracy costs\n\n"
      << "Error: the largest particle-position error at T (and the RMS over " << kSamples
      << " samples of the trajectory, at T k/" << kSamples << ") against the reference. Cost: "
      << "CPU seconds of one thread per simulated second, the minimum of up to " << s.repeats
      << " repeats and then " << s.retimeRounds
      << " more rounds that time every run of a system in turn, all methods interleaved, so "
         "that a drift of the machine's speed reaches every method alike (Release build, one "
         "run for all methods). Diverged runs are kept and marked. Methods:";
  for (const Method& m : methods) out << " `" << m.name << "` " << m.label << ";";
  out << " the last two are the peers, stepping the same systems through the same evalF.\n\n";

  out << "## Cheapest method per target error\n\n| system | error <= 1e-2 | 1e-4 | 1e-6 | "
         "1e-8 |\n|---|---|---|---|---|\n";
  for (const Case& c : cases) {
    out << "| " << c.name;
    const std::vector<Answer> any = answers(c.name, rows), ours = answers(c.name, rows, true);
    for (size_t k = 0; k < any.size(); ++k) {
      const Row* a = any[k].best;
      const Row* o = ours[k].best;
      if (!a) {
        out << " | none in the sweep";
        continue;
      }
      out << " | `" << a->solver << "` " << setting(*a) << ", " << fmt(a->secondsPerSimSecond)
          << " s/s";
      if (a != o)
        out << " (a3: "
            << (o ? "`" + o->solver + "` " + setting(*o) + ", " + fmt(o->secondsPerSimSecond) +
                        " s/s"
                  : std::string("none"))
            << ")";
    }
    out << " |\n";
  }
  out << "\n(s/s: CPU seconds per simulated second. Where a peer is cheapest, the cheapest of "
         "a3's own steppers follows in parentheses; `r` and `odeint-rk4` compute the same "
         "numbers, so between them the timing noise decides.)\n\n";

  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    out << "## " << c.name << "\n\n"
        << c.description << "; T = " << c.T << " s. Reference: " << refs[i].how << ".\n\n"
        << (c.rigid ? "The largest |C| is the rigid constraints' drift at the samples (a3's "
                      "steppers project after each step; the peers step evalF alone).\n\n"
                    : "")
        << "| solver | setting | steps | evalF | error at T | RMS error |"
        << (c.rigid ? " largest \\|C\\| |" : "")
        << " s per sim s | diverged |\n|---|---|---|---|---|---|" << (c.rigid ? "---|" : "")
        << "---|---|\n";
    for (const Row& r : rows) {
      if (r.system != c.name) continue;
      if (r.skipped) {
        out << "| `" << r.solver << "` | | | | | |" << (c.rigid ? " |" : "") << " | " << r.note
            << " |\n";
        continue;
      }
      out << "| `" << r.solver << "` | " << setting(r) << " | " << r.steps << " | " << r.evaluations
          << " | " << (r.diverged ? "-" : fmt(r.error.atT, "%.2e")) << " | "
          << (r.diverged ? "-" : fmt(r.error.rms, "%.2e")) << " | ";
      if (c.rigid) out << (r.diverged ? "-" : fmt(r.drift, "%.1e")) << " | ";
      out << fmt(r.secondsPerSimSecond) << " | " << (r.diverged ? "**diverged**" : "")
          << (r.note.empty() ? "" : " " + r.note) << " |\n";
    }
    out << "\n";
  }
}

// One gnuplot script (and its data) per system: log-log error at T against cost, one line per
// method, each point labelled with its step size or tolerance; diverged runs as crosses on the
// top edge.
void writePlot(const std::string& dir, const std::string& pngDir, const Case& c,
               const Reference& ref, const std::vector<Method>& methods,
               const std::vector<Row>& rows) {
  const std::string data = dir + "/" + c.name + ".dat";
  std::ofstream d(data);
  double top = 1e-16, bottom = 1e300;
  for (const Row& r : rows)
    if (r.system == c.name && !r.skipped && !r.diverged) {
      top = std::max(top, r.error.atT);
      bottom = std::min(bottom, std::max(r.error.atT, 1e-16));
    }
  const double ceiling = top * 30;  // where diverged runs are drawn
  std::vector<std::string> plotted;
  int block = 0;
  std::ostringstream plots;
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                           "#8c564b", "#17becf", "#000000", "#7f7f7f", "#bcbd22"};
  for (size_t mi = 0; mi < methods.size(); ++mi) {
    const Method& m = methods[mi];
    std::ostringstream stable, diverged;
    int ns = 0, nd = 0;
    for (const Row& r : rows) {
      if (r.system != c.name || r.solver != m.name || r.skipped) continue;
      const std::string label = fmt(r.value, "%g");
      if (r.diverged) {
        diverged << fmt(r.secondsPerSimSecond, "%.6e") << ' ' << fmt(ceiling, "%.6e") << ' '
                 << label << '\n';
        ++nd;
      } else {
        stable << fmt(r.secondsPerSimSecond, "%.6e") << ' '
               << fmt(std::max(r.error.atT, 1e-16), "%.6e") << ' ' << label << '\n';
        ++ns;
      }
    }
    const std::string colour = colours[mi % 10];
    const bool peer = isPeer(m.name);  // open circles, labels below
    if (ns > 0) {
      d << "# " << m.name << " stable\n" << stable.str() << "\n\n";
      plots << (plotted.empty() ? "" : ", \\\n     ") << "'" << data << "' index " << block
            << " using 1:2 with linespoints lw 2 pt " << (peer ? 6 : 7) << " ps 0.9 lc rgb '"
            << colour << "' title '" << m.label << "' noenhanced, '' index " << block
            << " using 1:2:3 with labels offset char " << (peer ? "0.8,-0.7" : "-0.8,0.6")
            << " font ',7' tc rgb '" << colour << "' notitle";
      plotted.push_back(m.name);
      ++block;
    }
    if (nd > 0) {
      d << "# " << m.name << " diverged\n" << diverged.str() << "\n\n";
      plots << (plotted.empty() ? "" : ", \\\n     ") << "'" << data << "' index " << block
            << " using 1:2 with points pt 2 ps 1.5 lw 2 lc rgb '" << colour << "' notitle";
      plotted.push_back(m.name + "-diverged");
      ++block;
    }
  }
  std::ofstream g(dir + "/" + c.name + ".gp");
  g << "set terminal pngcairo size 1100,750 font ',10'\n"
    << "set output '" << pngDir << "/" << c.name << ".png'\n"
    << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\n"
    << "set grid xtics ytics mxtics mytics lc rgb '#dddddd'\n"
    << "set xlabel 'cost: CPU seconds per simulated second (one thread)'\n"
    << "set ylabel 'largest particle-position error at T = " << c.T << " s'\n"
    << "set title \"" << c.name << ": " << c.description << "\\nreference: " << ref.how
    << "\\npoints labelled with h or tol; crosses on the top line: diverged\" font ',9' "
       "noenhanced\n"
    << "set key outside right top box font ',9'\n"
    << "set yrange [" << fmt(std::max(bottom / 10, 1e-16), "%.3e") << ":"
    << fmt(ceiling * 3, "%.3e") << "]\n";
  if (!plotted.empty()) g << "plot " << plots.str() << "\n";
}

// The observed order of the fixed-step methods on the simple system: the slope of log error
// against log h between the two finest settings with errors well above rounding.
int checkOrders(const std::vector<Method>& methods, const std::vector<Row>& rows) {
  int failures = 0;
  for (const Method& m : methods) {
    if (m.byTolerance || m.order == 0) continue;
    std::vector<const Row*> usable;
    bool adaptive = false;  // sub-steps of its own inside takeStep: no order in h to check
    for (const Row& r : rows) {
      if (r.system != "simple" || r.solver != m.name || r.skipped || r.diverged) continue;
      if (r.steps != std::lround(r.T / r.value)) adaptive = true;
      if (r.error.atT > 1e-10 && r.error.atT < 1e-1) usable.push_back(&r);
    }
    if (adaptive) {
      std::cout << "check: " << m.name << " on simple: takes sub-steps of its own, not checked\n";
      continue;
    }
    if (usable.size() < 2) {
      const bool skipped = std::any_of(rows.begin(), rows.end(), [&](const Row& r) {
        return r.system == "simple" && r.solver == m.name && r.skipped;
      });
      if (!skipped) {
        std::cerr << "check: " << m.name << ": fewer than two usable runs on simple\n";
        ++failures;
      }
      continue;
    }
    const Row& a = *usable[usable.size() - 2];
    const Row& b = *usable.back();
    const double slope = std::log(a.error.atT / b.error.atT) / std::log(a.value / b.value);
    const bool ok = std::abs(slope - m.order) < 0.3;
    std::cout << "check: " << m.name << " on simple: observed order " << fmt(slope, "%.2f")
              << " (theory " << m.order << ")" << (ok ? "" : "  FAILED") << "\n";
    if (!ok) ++failures;
  }
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Work-precision study of every registered stepper and two Boost.Odeint peers"};
  Settings s;
  std::string outDir, csvPath, plotDir;
  std::vector<std::string> only;
  bool png = false, check = false;
  app.add_flag("--quick", s.quick, "a coarse sweep (about a minute): checks that the tool works");
  app.add_flag("--smoke", s.smoke, "a tiny sweep of the small systems (seconds)");
  app.add_option("--out", outDir, "directory for the CSV, the Markdown report and the figures");
  app.add_option("--csv", csvPath, "CSV file (default: OUT/work_precision.csv)");
  app.add_option("--plot-dir", plotDir, "where gnuplot scripts and data go (default: OUT)");
  app.add_option("--systems", only,
                 "only these systems (simple pendulum chain cloth15 cloth64 bead double-pendulum "
                 "rope)");
  app.add_flag("--png", png, "run gnuplot to draw OUT/<system>.png");
  app.add_flag("--check", check, "fail unless the observed orders on simple match the theory");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (outDir.empty() && csvPath.empty()) {
    std::cerr << "a3-work-precision: give --out DIR or --csv FILE\n";
    return 2;
  }
  if (s.quick || s.smoke) {
    s.repeats = 1;
    s.shortRun = 0.0;
    s.runCap = s.smoke ? 0.02 : 0.15;
    s.maxValues = s.smoke ? 4 : 6;
    s.ladderStride = 2;
    s.referenceTol = 1e-11;
    s.checkTol = 1e-10;
    s.retimeRounds = 0;
  }
  // Costs are per thread: one thread, so that every method is measured the same way.
  a3::setThreadCount(1);

  std::vector<Case> cases;
  for (const Case& c : allCases()) {
    if (!only.empty() && std::find(only.begin(), only.end(), c.name) == only.end()) continue;
    if (s.smoke && (c.name == "cloth64" || c.name == "rope")) continue;
    cases.push_back(c);
  }
  if (cases.empty()) {
    std::cerr << "a3-work-precision: no such system; expected simple, pendulum, chain, cloth15, "
                 "cloth64, bead, double-pendulum or rope\n";
    return 2;
  }
  if (s.smoke)
    for (Case& c : cases) c.T = std::min(c.T, 1.0);

  const std::vector<Method> methods = allMethods();
  std::vector<Reference> refs;
  std::vector<Row> rows;
  for (const Case& c : cases) {
    const double t0 = threadSeconds();
    refs.push_back(reference(c, s));
    std::cout << c.name << ": reference " << refs.back().how << " ("
              << fmt(threadSeconds() - t0, "%.2f") << " s)\n"
              << std::flush;
    const size_t first = rows.size();
    for (const Method& m : methods) {
      const double t1 = threadSeconds();
      const size_t before = rows.size();
      sweep(c, m, refs.back(), s, rows);
      std::cout << "  " << m.name << ": " << rows.size() - before << " runs, "
                << fmt(threadSeconds() - t1, "%.2f") << " s\n"
                << std::flush;
    }
    const double t2 = threadSeconds();
    retime(c, methods, rows, first, s);
    std::cout << "  " << s.retimeRounds << " interleaved re-timings of every run, "
              << fmt(threadSeconds() - t2, "%.2f") << " s\n"
              << std::flush;
  }

  namespace fs = std::filesystem;
  if (!outDir.empty()) fs::create_directories(outDir);
  if (csvPath.empty()) csvPath = outDir + "/work_precision.csv";
  writeCsv(csvPath, rows);
  std::cout << "wrote " << csvPath << "\n";
  if (!outDir.empty()) {
    writeMarkdown(outDir + "/README.md", cases, refs, methods, rows, s);
    if (plotDir.empty()) plotDir = outDir;
    fs::create_directories(plotDir);
    for (size_t i = 0; i < cases.size(); ++i) {
      writePlot(plotDir, outDir, cases[i], refs[i], methods, rows);
      if (png) {
        const std::string cmd = "gnuplot '" + plotDir + "/" + cases[i].name + ".gp'";
        if (std::system(cmd.c_str()) != 0) {
          std::cerr << "a3-work-precision: gnuplot failed on " << cases[i].name << "\n";
          return 1;
        }
      }
    }
    std::cout << "wrote " << outDir << "/README.md" << (png ? " and the figures" : "") << "\n";
  }
  if (check && checkOrders(methods, rows) > 0) return 1;
  return 0;
}
