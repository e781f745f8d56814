// The performance targets, measured in one run and reported as ratios: spring kernel speed,
// threads, our RK4 against Boost.Odeint's, how the step cost grows with the particle count,
// the 15 × 15 cloth's steps per second, the implicit step at 60 Hz on 81 × 81 and as the cloth
// grows from 32 × 32 to 256 × 256, and the default
// thread count against one thread while busy loops load the cores. One-thread figures are
// measured on each core in turn (cores.h).

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "a3/parallel.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "cores.h"
#include "forces/springs.h"
#include "markdown_report.h"
#include "scalar_springs.h"
#include "steppers/implicit_euler.h"
#include "steppers/tolerance_control.h"
#include "systems/cloth_system.h"
#include "thread_clock.h"
#include "unit_cloth.h"

namespace {

namespace odeint = boost::numeric::odeint;

using a3::bench::unitCloth;

using a3::bench::threadSeconds;
double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Seconds per call of work(), the minimum over `blocks` blocks of calls lasting about
// `blockSeconds` each, on the thread's CPU clock (or the wall clock, for threaded work).
double perCall(const std::function<void()>& work, bool wall = false, int blocks = 7,
               double blockSeconds = 0.05) {
  auto now = wall ? wallSeconds : threadSeconds;
  work();  // warm up: scratch sized, caches filled
  long calls = 1;
  for (;;) {  // calibrate the number of calls per block
    const double t0 = now();
    for (long k = 0; k < calls; ++k) work();
    if (now() - t0 > 0.2 * blockSeconds) break;
    calls *= 2;
  }
  calls = std::max<long>(1, static_cast<long>(calls * 5));
  double best = 1e300;
  for (int b = 0; b < blocks; ++b) {
    const double t0 = now();
    for (long k = 0; k < calls; ++k) work();
    best = std::min(best, (now() - t0) / calls);
  }
  return best;
}

// The fastest single call of work() among `count` (wall clock): what the work costs when the
// machine lets every thread run; on a loaded machine blocks of calls mostly measure waiting.
double fastestCall(const std::function<void()>& work, int count = 300) {
  work();
  double best = 1e300;
  for (int k = 0; k < count; ++k) {
    const double t0 = wallSeconds();
    work();
    best = std::min(best, wallSeconds() - t0);
  }
  return best;
}

// A cloth state a few steps into the fall, slightly crumpled (a generic state).
a3::State crumpled(const a3::ClothSystem& c) {
  a3::State X = c.state();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  for (Eigen::Index k = 0; k < X.size() / 2; ++k) X[k] += u(rng);
  return X;
}

// Explicit steppers on a stiff cloth drift from a sane state: step with a small h and go back
// to the start every 200 steps (the cost of an explicit step does not depend on h).
struct Stepping {
  std::unique_ptr<a3::ClothSystem> sys;
  std::unique_ptr<a3::TimeStepper> stepper;
  double h;
  long steps = 0;
  void operator()() {
    stepper->takeStep(*sys, h);
    sys->projectState();
    if (++steps % 200 == 0) sys->reset();
  }
};

// Another program keeping `processes` cores busy: child processes spinning in a loop, pinned
// nowhere (the scheduler puts them where it likes), for the object's lifetime.
class BusyLoad {
 public:
  explicit BusyLoad(int processes) {
    for (int k = 0; k < processes; ++k) {
      const pid_t pid = fork();
      if (pid == 0) {
        // The child only spins (async-signal-safe), and dies with its parent or after 15 min.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        alarm(900);
        volatile unsigned long spin = 0;
        for (;;) spin = spin + 1;
      }
      if (pid > 0) pids_.push_back(pid);
    }
    if (processes > 0) usleep(50000);  // let the scheduler place them
  }
  ~BusyLoad() {
    for (pid_t pid : pids_) kill(pid, SIGKILL);
    for (pid_t pid : pids_) waitpid(pid, nullptr, 0);
  }
  BusyLoad(const BusyLoad&) = delete;
  BusyLoad& operator=(const BusyLoad&) = delete;

 private:
  std::vector<pid_t> pids_;
};

// Wall seconds of `steps` steps of a fresh simulation (a fresh system learns afresh whether its
// evaluations should split), as a3-headless runs them: the stepper, the projection and the
// divergence check; back to the start every 200 steps (120 for implicit Euler at 1/60).
double simulationSeconds(char solver, int n, double h, long steps, int threads) {
  a3::setThreadCount(threads);
  a3::Simulation sim(unitCloth(n), a3::findStepper(solver)->make(), h);
  const long cycle = solver == 'i' ? 120 : 200;
  const double t0 = wallSeconds();
  for (long k = 0; k < steps; ++k) {
    if (!sim.step()) throw std::runtime_error(std::string("diverged: ") + solver);
    if ((k + 1) % cycle == 0) sim.reset();
  }
  return wallSeconds() - t0;
}

// Wall seconds of `steps` steps of two fresh simulations of the same cloth, as
// simulationSeconds runs them, one with one thread and one with `threads`, in turns of `chunk`
// steps (which goes first alternating): {one thread's, the other's}. On a loaded machine the
// scheduler keeps its placement of the programs on the cores for longer than a run (a3 alone
// on a core, or sharing one), which moved the ratio of two runs one after the other by up to
// 30% with the same code on both sides; taking turns, both see the same placements.
std::pair<double, double> interleavedSeconds(char solver, int n, double h, long steps, int threads,
                                             long chunk) {
  a3::Simulation one(unitCloth(n), a3::findStepper(solver)->make(), h);
  a3::Simulation many(unitCloth(n), a3::findStepper(solver)->make(), h);
  const long cycle = solver == 'i' ? 120 : 200;
  double seconds[2] = {0.0, 0.0};
  long done[2] = {0, 0};
  auto run = [&](int which, long count) {
    a3::Simulation& sim = which == 0 ? one : many;
    a3::setThreadCount(which == 0 ? 1 : threads);
    const double t0 = wallSeconds();
    for (long k = 0; k < count; ++k) {
      if (!sim.step()) throw std::runtime_error(std::string("diverged: ") + solver);
      if (++done[which] % cycle == 0) sim.reset();
    }
    seconds[which] += wallSeconds() - t0;
  };
  for (long turn = 0; done[0] < steps; ++turn) {
    const long count = std::min(chunk, steps - done[0]);
    const int first = turn % 2;
    run(first, count);
    run(1 - first, count);
  }
  return {seconds[0], seconds[1]};
}

using a3::bench::fmt;

struct Report {
  std::ostringstream md;
  void target(const std::string& what, const std::string& measured, const std::string& goal,
              bool met) {
    md << "| " << what << " | " << measured << " | " << goal << " | "
       << (met ? "met" : "**not met**") << " |\n";
    std::cout << what << ": " << measured << " (target " << goal << ") "
              << (met ? "met" : "NOT MET") << "\n"
              << std::flush;
  }
};

// "CPU 0 x, CPU 1 y" for one value per core.
std::string eachCore(const std::vector<int>& cores, const std::vector<std::string>& values) {
  std::string s;
  for (size_t k = 0; k < cores.size(); ++k)
    s += (k ? ", CPU " : "CPU ") + std::to_string(cores[k]) + " " + values[k];
  return s;
}

// f() on each core in turn, the calling thread pinned to it.
template <class F>
auto onEachCore(const std::vector<int>& cores, F f) {
  std::vector<decltype(f())> values;
  for (int core : cores) {
    const a3::bench::PinnedToCore pin(core);
    values.push_back(f());
  }
  return values;
}

size_t fastest(const std::vector<double>& seconds) {
  return static_cast<size_t>(std::min_element(seconds.begin(), seconds.end()) - seconds.begin());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Measures the performance targets in one run; prints and writes a Markdown table"};
  std::string out;
  app.add_option("--out", out, "Markdown file to write");
  std::string bullet;
  app.add_option("--bullet", bullet,
                 "a3-bullet-peer's Markdown (make bench writes it first): its goal table is "
                 "added as a target and a section")
      ->check(CLI::ExistingFile);
  std::vector<std::string> only;
  app.add_option("--only", only,
                 "measure only these: kernel threads odeint exponent small implicit "
                 "implicit-scaling preconditioners load");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  auto want = [&](const char* what) {
    return only.empty() || std::find(only.begin(), only.end(), what) != only.end();
  };
  const int threads = a3::threadCount();
  const std::vector<int> cores = a3::bench::allowedCores();
  Report r;
  std::string loadTable;
  double kernelRate = 0;  // springs per second of evalF at 128 x 128, one thread, fastest core
  r.md << "| target | measured (one run) | goal | |\n|---|---|---|---|\n";
  // The worker thread starts now, before any pinning, so that it may run on every core.
  {
    a3::setThreadCount(std::max(2, threads));
    auto c = unitCloth(128);
    a3::State f(c->state().size());
    c->evalF(c->state(), 0.0, f);
  }

  // --- 1. the spring kernel: evalF of the 128 × 128 cloth on one thread -----------------------
  a3::setThreadCount(1);
  if (want("kernel")) {
    auto c = unitCloth(128);
    const a3::State X = crumpled(*c);
    a3::State f(X.size());
    const a3::Springs& springs = *c->find<a3::Springs>();
    const a3::bench::ScalarSprings scalar(springs);
    struct Kernel {
      double evalF, plain;
    };
    const std::vector<Kernel> k = onEachCore(cores, [&] {
      const double evalF = perCall([&] { c->evalF(X, 0.0, f); });
      return Kernel{evalF, perCall([&] { scalar.forces(X.data(), f.data(), c->particleCount()); })};
    });
    std::vector<double> seconds;
    std::vector<std::string> each;
    for (const Kernel& e : k) {
      seconds.push_back(e.evalF);
      each.push_back(fmt(springs.size() / e.evalF / 1e6, "%.0f") + " M (" +
                     fmt(e.plain / e.evalF, "%.2f") + " x its scalar loop, " +
                     fmt(springs.size() / e.plain / 1e6, "%.0f") + " M/s)");
    }
    const Kernel& best = k[fastest(seconds)];
    const double rate = springs.size() / best.evalF;
    kernelRate = rate;
    r.target("evalF of 128 x 128 cloth, 1 thread",
             fmt(rate / 1e6, "%.0f") + " M springs/s on the fastest core (" +
                 fmt(rate / 300e6, "%.2f") + " x the goal; " +
                 fmt(best.plain / best.evalF, "%.2f") +
                 " x the plain scalar spring loop measured alongside on that core); each core: " +
                 eachCore(cores, each),
             ">= 300 M springs/s", rate >= 300e6);
  }

  // --- 2. threads: evalF wall time on 1 and 2 threads ----------------------------------------
  // One thread on each core (pinned), then two threads (free to run on every core). The ideal
  // split gives each core particles in proportion to its speed: the two threads then take
  // 1 / Σ 1/T_c, half the harmonic mean of the cores' one-thread times T_c. The speedup is
  // taken against that mean; with equally fast cores it is the plain one-thread time.
  if (want("threads"))
    for (int n : {128, 256}) {
      auto c = unitCloth(n);
      const a3::State X = crumpled(*c);
      a3::State f(X.size());
      auto work = [&] { c->evalF(X, 0.0, f); };
      a3::setThreadCount(1);
      const std::vector<double> oneFastest = onEachCore(cores, [&] { return fastestCall(work); });
      const std::vector<double> one = onEachCore(cores, [&] { return perCall(work, true); });
      a3::setThreadCount(2);
      const double twoFastest = fastestCall(work);
      const double two = perCall(work, true);
      a3::setThreadCount(1);
      auto harmonicMean = [](const std::vector<double>& t) {
        double sum = 0;
        for (double v : t) sum += 1 / v;
        return t.size() / sum;
      };
      const double speedup = harmonicMean(oneFastest) / twoFastest;
      std::vector<std::string> each;
      for (double t : oneFastest) each.push_back(fmt(t * 1e6, "%.0f") + " us");
      r.target("evalF " + std::to_string(n) + " x " + std::to_string(n) + ", 2 threads vs 1 (wall)",
               fmt(speedup, "%.2f") + " x, fastest call against fastest call: one thread " +
                   eachCore(cores, each) + ", two threads " + fmt(twoFastest * 1e6, "%.0f") +
                   " us (" + fmt(100 * speedup / 2, "%.0f") +
                   "% of the ideal split); against the fastest core alone " +
                   fmt(oneFastest[fastest(oneFastest)] / twoFastest, "%.2f") +
                   " x; over blocks of calls " + fmt(harmonicMean(one) / two, "%.2f") + " x",
               ">= 1.7 x", speedup >= 1.7);
    }

  // --- 3. our RK4 step against Boost.Odeint's runge_kutta4 on the same system ----------------
  if (want("odeint"))
    for (int n : {15, 64, 128}) {
      struct Pair {
        double ours, peer;
      };
      const std::vector<Pair> pairs = onEachCore(cores, [&] {
        Stepping ours{unitCloth(n), a3::findStepper('r')->make(), 1e-5};
        // odeint steps its own state through the very same system object (evalF is pure), so
        // that both use the same scratch memory and only the steppers differ.
        const a3::ClothSystem& sys = *ours.sys;
        using RK4 = odeint::runge_kutta4<a3::State, double, a3::State, double,
                                         odeint::vector_space_algebra>;
        RK4 rk4;
        const a3::State x0 = sys.state();
        a3::State x = x0;
        double t = 0;
        long steps = 0;
        auto rhs = [&](const a3::State& X, a3::State& dXdt, double time) {
          sys.evalF(X, time, dXdt);
        };
        // The same work as `ours` around the step: the pins put on their trajectory.
        auto peer = [&] {
          rk4.do_step(rhs, x, t, 1e-5);
          t += 1e-5;
          sys.project(x, {}, t, 1e-5);
          if (++steps % 200 == 0) x = x0;
        };
        // Interleaved, so that both see the same machine.
        Pair p{1e300, 1e300};
        for (int k = 0; k < 5; ++k) {
          p.ours = std::min(p.ours, perCall(std::ref(ours), false, 3));
          p.peer = std::min(p.peer, perCall(peer, false, 3));
        }
        return p;
      });
      // Judged on the core where the pair ran fastest (a core slowed by the host is noisy too).
      std::vector<double> pairSeconds;
      std::vector<std::string> each;
      for (const Pair& p : pairs) {
        pairSeconds.push_back(p.ours + p.peer);
        each.push_back(fmt(p.ours / p.peer, "%.3f") + " (" + fmt(p.ours * 1e6, "%.1f") + " vs " +
                       fmt(p.peer * 1e6, "%.1f") + " us)");
      }
      const Pair& best = pairs[fastest(pairSeconds)];
      r.target(
          "RK4 step / odeint runge_kutta4 step, " + std::to_string(n) + " x " + std::to_string(n),
          fmt(best.ours / best.peer, "%.3f") + " on the fastest core; " + eachCore(cores, each),
          "<= 1.05", best.ours / best.peer <= 1.05);
    }

  // --- 4. cost per step against the number of particles, explicit steppers -------------------
  if (want("exponent"))
    for (const a3::StepperInfo& info : a3::steppers()) {
      auto probe = info.make();
      if (dynamic_cast<a3::ToleranceControl*>(probe.get())) continue;  // adaptive: cost varies
      // The least-squares slope of log(time per step) against log(particles) on one core, and
      // the sweep's seconds per step summed (slope -1 if the stepper is implicit, whose cost
      // depends on its solver's iterations, or fails).
      struct Fit {
        double slope, seconds;
      };
      const std::vector<Fit> fits = onEachCore(cores, [&] {
        std::vector<double> logN, logT;
        double seconds = 0;
        for (int n : {32, 64, 128, 256}) {
          Stepping s{unitCloth(n), info.make(), 1e-5};
          try {
            s();
          } catch (const std::exception&) {
            return Fit{-1.0, 0.0};
          }
          if (s.stepper->lastStep().linearIterations > 0) return Fit{-1.0, 0.0};
          const double t = perCall(std::ref(s), false, 5, 0.03);
          seconds += t;
          logN.push_back(std::log(static_cast<double>(n) * n));
          logT.push_back(std::log(t));
        }
        const double mx = std::accumulate(logN.begin(), logN.end(), 0.0) / logN.size();
        const double my = std::accumulate(logT.begin(), logT.end(), 0.0) / logT.size();
        double sxy = 0, sxx = 0;
        for (size_t k = 0; k < logN.size(); ++k) {
          sxy += (logN[k] - mx) * (logT[k] - my);
          sxx += (logN[k] - mx) * (logN[k] - mx);
        }
        return Fit{sxy / sxx, seconds};
      });
      if (fits.front().slope < 0) continue;
      // Judged on the core where the sweep ran fastest.
      std::vector<double> sweepSeconds;
      std::vector<std::string> each;
      for (const Fit& f : fits) {
        sweepSeconds.push_back(f.seconds);
        each.push_back(fmt(f.slope, "%.3f"));
      }
      const double slope = fits[fastest(sweepSeconds)].slope;
      r.target(std::string("step cost exponent, ") + std::string(info.name) +
                   ", n = 32 ... 256 (1 thread)",
               fmt(slope, "%.3f") + " on the fastest core; " + eachCore(cores, each),
               "1.00 +- 0.05", std::abs(slope - 1.0) <= 0.05);
    }

  // --- 5. the 15 × 15 cloth with RK4 -------------------------------------------------------
  if (want("small")) {
    const std::vector<double> step = onEachCore(cores, [&] {
      Stepping s{unitCloth(15), a3::findStepper('r')->make(), 1e-3};
      return perCall(std::ref(s));
    });
    const double best = step[fastest(step)];
    std::vector<std::string> each;
    for (double t : step) each.push_back(fmt(1 / t, "%.0f"));
    // Springs per second over the step (4 evaluations of every spring), against the kernel's
    // rate at 128 x 128 measured above: what the fixed costs of a small step take.
    const double springsPerStep = 4.0 * unitCloth(15)->find<a3::Springs>()->size();
    const std::string against = kernelRate > 0
                                    ? ", " + fmt(springsPerStep / best / 1e6, "%.0f") +
                                          " M springs/s over the step, " +
                                          fmt(springsPerStep / best / kernelRate, "%.2f") +
                                          " x the 128 x 128 evalF rate measured above"
                                    : "";
    r.target("15 x 15 cloth, RK4 steps per second (1 thread)",
             fmt(1 / best, "%.0f") + " on the fastest core (" + fmt(1 / best / 50000, "%.2f") +
                 " x the goal of 50,000, " + fmt(1 / best / 100000, "%.2f") +
                 " x the goal of 100,000" + against + "); each core: " + eachCore(cores, each),
             ">= 100,000", 1 / best >= 100000);
  }

  // --- 6. implicit Euler, 81 × 81 at h = 1/60 ---------------------------------------------------
  if (!want("implicit")) {
    // skipped
  } else if (const a3::StepperInfo* info = a3::findStepper('i')) {
    // Two simulated seconds from the start, again and again: the fall, the swing back and
    // the first settling, whose linear solves differ (1 to 60 iterations).
    constexpr long kCycle = 120;
    const std::vector<double> step = onEachCore(cores, [&] {
      auto sys = unitCloth(81);
      auto stepper = info->make();
      long steps = 0;
      return perCall(
          [&] {
            stepper->takeStep(*sys, 1.0 / 60);
            sys->projectState();
            if (++steps % kCycle == 0) sys->reset();
          },
          false, 5, 0.2);
    });
    // Linear iterations per step over one cycle, from a fresh cloth and stepper.
    auto fresh = unitCloth(81);
    auto counted = info->make();
    long linear = 0;
    for (long k = 0; k < kCycle; ++k) {
      counted->takeStep(*fresh, 1.0 / 60);
      fresh->projectState();
      linear += counted->lastStep().linearIterations;
    }
    const double best = step[fastest(step)];
    std::vector<std::string> each;
    for (double t : step) each.push_back(fmt(t * 1e3, "%.2f") + " ms");
    r.target("implicit Euler step, 81 x 81 cloth, h = 1/60 (1 thread)",
             fmt(best * 1e3, "%.2f") + " ms on the fastest core (" + fmt(best * 1e3 / 10, "%.2f") +
                 " x the limit; " + fmt(static_cast<double>(linear) / kCycle, "%.1f") +
                 " linear iterations/step over the first 2 s); each core: " + eachCore(cores, each),
             "<= 10 ms", best <= 10e-3);
  } else {
    r.md << "| implicit Euler step, 81 x 81, h = 1/60 | no stepper `i` registered | <= 10 ms | |\n";
  }

  // --- 6b. implicit Euler as the cloth grows: n = 32, 64, 128, 256 at h = 1/60 ---------------
  // The first 2 s of the fall (120 steps) from a fresh cloth and stepper, every step timed: the
  // mean per step (not the cheapest block: the solves of the fall and of the swing back differ
  // by ten times), the least over 3 runs (1 from 128 x 128 up); one thread on its CPU clock, then
  // the default threads on the wall clock at 128 x 128 (2 runs). The cost exponent is that of the
  // step cost in the particle count, from 32 x 32 to 256 x 256.
  if (want("implicit-scaling")) {
    if (const a3::StepperInfo* info = a3::findStepper('i')) {
      constexpr long kSteps = 120;
      struct Run {
        double seconds;  // per step
        double iterations;
      };
      auto run = [&](int n, int threadCount, int rounds) {
        a3::setThreadCount(threadCount);
        Run best{1e300, 0};
        for (int round = 0; round < rounds; ++round) {
          auto sys = unitCloth(n);
          auto stepper = info->make();
          stepper->takeStep(*sys, 1.0 / 60);  // scratch sized outside the clock
          sys->reset();
          long linear = 0;
          auto now = threadCount == 1 ? threadSeconds : wallSeconds;
          const double t0 = now();
          for (long k = 0; k < kSteps; ++k) {
            stepper->takeStep(*sys, 1.0 / 60);
            sys->projectState();
            linear += stepper->lastStep().linearIterations;
          }
          const double perStep = (now() - t0) / kSteps;
          if (perStep < best.seconds) best = {perStep, static_cast<double>(linear) / kSteps};
        }
        a3::setThreadCount(1);
        return best;
      };
      const int sizes[] = {32, 64, 128, 256};
      Run one[4];
      for (int k = 0; k < 4; ++k) one[k] = run(sizes[k], 1, sizes[k] >= 128 ? 1 : 3);
      const Run two = run(128, std::max(2, threads), 2);
      const double exponent = std::log(one[3].seconds / one[0].seconds) / std::log(64.0);
      std::string each;
      for (int k = 0; k < 4; ++k)
        each += (k ? "; " : "") + std::to_string(sizes[k]) + ": " +
                fmt(one[k].seconds * 1e3, "%.3g") + " ms, " + fmt(one[k].iterations, "%.1f") +
                " iterations";
      r.target(
          "implicit Euler step cost exponent in the particle count, n = 32 ... 256, "
          "h = 1/60, first 2 s (1 thread)",
          fmt(exponent, "%.3f") + " (" + each + ")", "<= 1.15", exponent <= 1.15);
      r.target("implicit Euler step, 128 x 128, h = 1/60, first 2 s, " +
                   std::to_string(std::max(2, threads)) + " threads (wall)",
               fmt(two.seconds * 1e3, "%.2f") + " ms (" + fmt(two.seconds * 1e3 / 8, "%.2f") +
                   " x the limit; one thread " + fmt(one[2].seconds * 1e3, "%.2f") + " ms, " +
                   fmt(one[2].seconds / two.seconds, "%.2f") + " x faster)",
               "<= 8 ms", two.seconds <= 8e-3);
    }
  }

  // --- 6c. implicit Euler's preconditioners side by side -------------------------------------
  // Block Jacobi (the default) and aggregation multigrid (linalg/aggregation_multigrid.h) on the
  // same first 2 s of the fall at h = 1/60, one thread, turn about; the spring cloth of the
  // sections above and the triangle cloth (cloth-bw's sheet, whose stiffness makes block
  // Jacobi's iterations grow fastest). Per step: CPU time and CG iterations.
  if (want("preconditioners")) {
    using Preconditioner = a3::ImplicitEuler::Preconditioner;
    constexpr long kSteps = 120;
    auto run = [&](const a3::ClothParams& p, Preconditioner which) {
      auto sys = std::make_unique<a3::ClothSystem>(p);
      a3::ImplicitEuler stepper;
      stepper.setPreconditioner(which);
      stepper.takeStep(*sys, 1.0 / 60);  // pattern and hierarchy built outside the clock
      sys->reset();
      long linear = 0;
      const double t0 = threadSeconds();
      for (long k = 0; k < kSteps; ++k) {
        stepper.takeStep(*sys, 1.0 / 60);
        sys->projectState();
        linear += stepper.lastStep().linearIterations;
      }
      return std::pair<double, double>{(threadSeconds() - t0) / kSteps,
                                       static_cast<double>(linear) / kSteps};
    };
    a3::setThreadCount(1);
    for (bool triangles : {false, true})
      for (int n : {32, 64, 128}) {
        a3::ClothParams p = a3::ClothParams::classic();
        p.mass = 1.0;
        p.n = n;
        if (triangles) {
          p = a3::withTriangles(a3::ClothParams{});
          p.n = n;
        }
        const auto jacobi = run(p, Preconditioner::kBlockJacobi);
        const auto multigrid = run(p, Preconditioner::kMultigrid);
        const std::string size = std::to_string(n) + " x " + std::to_string(n);
        r.target("implicit Euler preconditioners, " + size +
                     (triangles ? " triangles" : " springs") + ", h = 1/60, first 2 s (1 thread)",
                 "block Jacobi " + fmt(jacobi.first * 1e3, "%.3g") + " ms, " +
                     fmt(jacobi.second, "%.1f") + " iterations; multigrid " +
                     fmt(multigrid.first * 1e3, "%.3g") + " ms, " + fmt(multigrid.second, "%.1f") +
                     " iterations (" + fmt(jacobi.first / multigrid.first, "%.2f") +
                     " x the speed of block Jacobi)",
                 "multigrid faster", multigrid.first < jacobi.first);
      }
  }

  // --- 7. threads on a busy machine: two threads against one ----------------------------------
  // The library's default is one thread (a busy machine cannot slow a default run); this
  // measures what asking for two (--threads 2) gives and costs, quiet and with other programs
  // running.
  // Busy loops in 0, 1 and 2 child processes; for each solver and size the same number of steps
  // of a fresh simulation with the default thread count and with one thread, taking turns in
  // chunks of about 25 ms (interleavedSeconds), 9 rounds; the median of the rounds' ratios of
  // wall times.
  // The steps are as many as take about 0.25 s on one thread (explicit: at least 64, implicit
  // at least 12).
  if (want("load")) {
    struct Case {
      char solver;
      int n;
      double h;
    };
    std::vector<Case> cases;
    for (char solver : {'e', 't', 'r', 'i'})
      for (int n : {15, 64, 128}) cases.push_back({solver, n, solver == 'i' ? 1.0 / 60 : 1e-5});
    std::vector<long> steps;
    // Runs of about a quarter of a second: on a loaded machine the scheduler hands out the
    // cores in slices of milliseconds, and a run of a few slices would measure its luck (with
    // 0.05 s, the 15 x 15 rows, the same code on both sides, ranged from 0.95 to 1.57).
    constexpr double kRunSeconds = 0.25;
    // Explicit runs of at least 64 steps, so that the choice is made within a run many times
    // over (a run of a few steps would measure the first evaluations' trials alone).
    // The two runs take turns in chunks of about kTurnSeconds (at least one step).
    constexpr double kTurnSeconds = 0.025;
    std::vector<long> chunks;
    for (const Case& c : cases) {
      const double once = simulationSeconds(c.solver, c.n, c.h, 10, 1) / 10;
      const long least = c.solver == 'i' ? 12 : 64;
      steps.push_back(std::clamp(static_cast<long>(kRunSeconds / once), least, 100000L));
      chunks.push_back(std::max(1L, static_cast<long>(kTurnSeconds / once)));
    }
    constexpr int kRounds = 9;
    constexpr int kTwo = 2;
    const int loads[] = {0, 1, 2};
    // ratio[case][load], and one thread's ms per step beside it
    std::vector<std::array<double, 3>> ratio(cases.size()), oneMs(cases.size());
    double worst = 0, quiet128 = 0;
    for (int l = 0; l < 3; ++l) {
      const BusyLoad load(loads[l]);
      for (size_t k = 0; k < cases.size(); ++k) {
        const Case& c = cases[k];
        // The median of the rounds' ratios: another program's bursts land on one run or the
        // other (the 15 x 15 rows, whose evaluations never split, show that noise).
        std::vector<double> ratios, ones;
        for (int round = 0; round < kRounds; ++round) {
          const auto [one, dflt] =
              interleavedSeconds(c.solver, c.n, c.h, steps[k], kTwo, chunks[k]);
          ratios.push_back(dflt / one);
          ones.push_back(one);
        }
        std::sort(ratios.begin(), ratios.end());
        std::sort(ones.begin(), ones.end());
        ratio[k][l] = ratios[kRounds / 2];
        oneMs[k][l] = 1e3 * ones[kRounds / 2] / steps[k];
        if (l > 0) worst = std::max(worst, ratio[k][l]);
        if (l == 0 && c.n == 128) quiet128 = std::max(quiet128, ratio[k][l]);
        std::cout << "  load " << loads[l] << ", " << c.solver << " " << c.n << ": "
                  << fmt(ratio[k][l], "%.3f") << " (" << fmt(oneMs[k][l], "%.3g")
                  << " ms per step on one thread)\n"
                  << std::flush;
      }
    }
    r.target(
        "two threads / one thread, wall time, solvers e t r i at 128 x 128 on a quiet "
        "machine",
        "at most " + fmt(quiet128, "%.3f") + "; under load at worst " + fmt(worst, "%.3f") +
            " (table below; the default is one thread)",
        "< 1 (a speedup)", quiet128 < 1.0);
    std::ostringstream table;
    table << "\n### Two threads against one, with other programs running\n\n"
             "Wall time of the same steps of a fresh simulation (Simulation::step, as a3-headless "
             "runs it) with two threads over that with one thread, the two taking "
             "turns in chunks of about 25 ms of steps: the median ratio of "
          << kRounds
          << " rounds; the load is 0, 1 or 2 child processes spinning in a loop, started by "
             "a3-targets and pinned nowhere. In brackets: one thread's ms per step beside it. "
             "Explicit solvers at h = 1e-5, implicit Euler at h = 1/60. At 15 x 15 no evaluation "
             "splits (too few particles): those rows are the same code on both sides, and show "
             "how far the machine's noise alone moves a ratio.\n\n"
             "| solver | n | steps | no load | one core busy | both cores busy |\n"
             "|---|---|---|---|---|---|\n";
    for (size_t k = 0; k < cases.size(); ++k) {
      table << "| " << cases[k].solver << " | " << cases[k].n << " | " << steps[k] << " |";
      for (int l = 0; l < 3; ++l)
        table << " " << fmt(ratio[k][l], "%.3f") << " (" << fmt(oneMs[k][l], "%.3g") << ") |";
      table << "\n";
    }
    loadTable = table.str();
  }
  a3::setThreadCount(threads);

  // Bullet beside a3: measured by a3-bullet-peer in a run of its own (both simulators in
  // turn on one core); its goal table is taken over as it stands, with the row's verdict.
  std::string bulletSection;
  if (!bullet.empty()) {
    std::ifstream in(bullet);
    std::vector<std::string> table;
    bool inGoal = false;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("## ", 0) == 0) {
        if (inGoal && !table.empty()) break;
        inGoal = line == "## Goal";
      } else if (inGoal && line.rfind("|", 0) == 0) {
        table.push_back(line);
      }
    }
    // Rows after the header and the rule: "| n | a3 i / Bullet default | ... | cost | strain |".
    double worst = 0;
    int rows = 0;
    bool costMet = true, strainMet = true;
    for (size_t k = 2; k < table.size(); ++k) {
      std::vector<std::string> cells;
      std::stringstream row(table[k]);
      for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
      if (cells.size() < 10) continue;
      worst = std::max(worst, std::atof(cells[2].c_str()));
      costMet = costMet && cells[8].find("not met") == std::string::npos;
      strainMet = strainMet && cells[9].find("not met") == std::string::npos;
      ++rows;
    }
    if (rows == 0) {
      std::cerr << bullet << ": no goal table (a \"## Goal\" section with a table) found\n";
      return 1;
    }
    r.target(
        "a3's implicit Euler / Bullet's default soft-body cloth, CPU time per simulated s, "
        "h = 1/60, n = 15 32 64 128 (a3-bullet-peer's run)",
        "at most " + fmt(worst, "%.2f") + " x; strain held below Bullet's at every n: " +
            (strainMet ? "yes" : "no") + " (table below)",
        "<= 1 at every n, strain bounded", costMet && strainMet);
    std::ostringstream section;
    section << "\n### Bullet's cloth beside a3's\n\nFrom `a3-bullet-peer` (" << bullet
            << ", written earlier in the same `make bench`; the settings, every simulator's "
               "cost and strain, and notes are there):\n\n";
    for (const std::string& line : table) section << line << "\n";
    bulletSection = section.str();
  }

  if (!out.empty()) {
    std::ofstream f(out);
    f << "# Performance targets\n\nMeasured by `a3-targets` in one run (Release build). Times "
         "are the minimum over blocks of calls on the thread's CPU clock (wall clock for the "
         "thread comparison). Cloths weigh 1 whatever n.\n\nEvery one-thread figure is "
         "measured on each core in turn, the thread pinned to it: on a virtual machine one "
         "core can run much slower than the other for minutes (another guest on the same "
         "physical core), and the plain scalar loop measured alongside shows it. Each figure is "
         "judged on the core where that measurement ran fastest (a slowed core is also a noisy "
         "one), and the two-thread speedup against the harmonic mean of the cores' one-thread "
         "times (what the ideal split of the particles between these cores would halve).\n\n"
      << r.md.str() << loadTable << bulletSection;
    std::cout << "wrote " << out << "\n";
  }
  return 0;
}
