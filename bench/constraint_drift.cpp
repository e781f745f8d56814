// constraint_drift: how far the rigid constraints drift, |C| and |Ċ| at their largest over a
// run (100 s by default), for every solver that steps them at its default step, without drift
// control, with Witkin's feedback terms and with the projection after each step. Prints one
// Markdown table per system. A run that stops early shows why and when: "broken" (a
// constraint violated by more than 10% of its length), "conflict" (the constraint force could
// not meet what the constraints need) or "blew up" (a state entry beyond 1e6 or not finite).
// Nothing is timed.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "constraints/rigid_constraints.h"
#include "systems/constrained_systems.h"

namespace {

using namespace a3;

using Maker = std::function<std::unique_ptr<MechanicalSystem>(const DriftControl&)>;

struct System {
  std::string label;
  Maker make;
};

struct Drift {
  double c = 0.0, rate = 0.0;  // max |C|, max |Ċ|
  double stopped = -1.0;       // the time of a divergence, or -1
  const char* why = "";        // what stopped it
};

Drift run(const Maker& make, const DriftControl& drift, const StepperInfo& solver, double T) {
  auto owned = make(drift);
  MechanicalSystem& s = *owned;
  const double h = solver.defaultStep;
  Simulation sim(std::move(owned), solver.make(), h);
  const long n = std::lround(T / h);
  Drift out;
  for (long k = 0; k < n; ++k) {
    if (!sim.step()) {
      out.stopped = s.time();
      const std::string& message = *sim.divergence();
      out.why = message.find("is broken") != std::string::npos  ? "broken"
                : message.find("conflict") != std::string::npos ? "conflict"
                                                                : "blew up";
      break;
    }
    const ConstPoints x = positions(s.state()), v = velocities(s.state());
    out.c = std::max(out.c, s.rigidConstraints().violation(x));
    out.rate = std::max(out.rate, s.rigidConstraints().rateViolation(x, v));
  }
  return out;
}

std::string cell(const Drift& d) {
  char buf[96];
  if (d.stopped >= 0)
    std::snprintf(buf, sizeof buf, "%s at %.3g s", d.why, d.stopped);
  else
    std::snprintf(buf, sizeof buf, "%.1e / %.1e", d.c, d.rate);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"|C| and |C'| of the constrained systems for every solver and drift control"};
  double T = 100.0, ks = 100.0, kd = 20.0;
  app.add_option("--until", T, "simulated seconds of each run")->check(CLI::PositiveNumber);
  app.add_option("--ks", ks, "feedback stiffness k_s (1/s^2)")->check(CLI::NonNegativeNumber);
  app.add_option("--kd", kd, "feedback damping k_d (1/s)")->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  const std::vector<System> systems = {
      {"bead (R = 1, from 2 rad)",
       [](const DriftControl& d) {
         BeadParams p;
         p.startAngle = 2.0;
         p.drift = d;
         return makeBead(p);
       }},
      {"rod-pendulum",
       [](const DriftControl& d) {
         RodPendulumParams p;
         p.drift = d;
         return makeRodPendulum(p);
       }},
      {"double-pendulum",
       [](const DriftControl& d) {
         DoublePendulumParams p;
         p.drift = d;
         return makeDoublePendulum(p);
       }},
      {"rod-chain (3 links)",
       [](const DriftControl& d) {
         RodChainParams p;
         p.drift = d;
         return makeRodChain(p);
       }},
      {"rope (30 links)",
       [](const DriftControl& d) {
         RodChainParams p = RodChainParams::rope();
         p.drift = d;
         return makeRodChain(p);
       }},
  };
  const DriftControl none{0.0, 0.0, false}, feedback{ks, kd, false}, projection{0.0, 0.0, true};
  std::printf(
      "max |C| / max |C'| (m, m/s) over %g s at each solver's default step; feedback "
      "k_s = %g, k_d = %g\n",
      T, ks, kd);
  for (const System& sys : systems) {
    std::printf("\n%s\n\n", sys.label.c_str());
    std::printf("| solver | h | none | feedback | projection |\n|---|---|---|---|---|\n");
    for (const StepperInfo& solver : steppers()) {
      if (!solver.rigidConstraints) {
        std::printf("| %c (%s) | %g | refused | refused | refused |\n", solver.letter,
                    std::string(solver.name).c_str(), solver.defaultStep);
        continue;
      }
      std::printf("| %c (%s) | %g | %s | %s | %s |\n", solver.letter,
                  std::string(solver.name).c_str(), solver.defaultStep,
                  cell(run(sys.make, none, solver, T)).c_str(),
                  cell(run(sys.make, feedback, solver, T)).c_str(),
                  cell(run(sys.make, projection, solver, T)).c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
