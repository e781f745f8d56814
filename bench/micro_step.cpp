// One step of every registered stepper on the n×n cloth (n = 8 … 256); our RK4 against
// Boost.Odeint's runge_kutta4 on the same system; the implicit step at h = 1/60 with its
// linear-solver iterations as a counter.

#include <benchmark/benchmark.h>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <memory>
#include <string>

#include "a3/parallel.h"
#include "a3/stepper_registry.h"
#include "systems/cloth_system.h"
#include "unit_cloth.h"

namespace {

namespace odeint = boost::numeric::odeint;

using a3::bench::unitCloth;

// Explicit steppers drift away from a sane state on a stiff cloth; back to the start every
// kResetEvery steps (outside the timing). The cost of an explicit step does not depend on h.
constexpr int kResetEvery = 200;
constexpr double kSmallStep = 1e-5;

// range(0) = n, range(1) = index into steppers().
void BM_Step(benchmark::State& state) {
  a3::setThreadCount(1);
  const a3::StepperInfo& info = a3::steppers()[state.range(1)];
  auto sys = unitCloth(static_cast<int>(state.range(0)));
  auto stepper = info.make();
  state.SetLabel(std::string(info.name));
  long linear = 0, steps = 0;
  for (auto _ : state) {
    stepper->takeStep(*sys, kSmallStep);
    sys->projectState();
    linear += stepper->lastStep().linearIterations;
    if (++steps % kResetEvery == 0) {
      state.PauseTiming();
      sys->reset();
      state.ResumeTiming();
    }
  }
  state.counters["particles"] = sys->particleCount();
  state.counters["particles/s"] =
      benchmark::Counter(sys->particleCount(), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["evalF/step"] = static_cast<double>(stepper->evaluations()) / steps;
  state.counters["linear_iterations/step"] = static_cast<double>(linear) / steps;
}

void everyStepperAndSize(benchmark::internal::Benchmark* b) {
  for (size_t s = 0; s < a3::steppers().size(); ++s)
    for (int n : {8, 16, 32, 64, 128, 256}) b->Args({n, static_cast<long>(s)});
  b->ArgNames({"n", "stepper"});
}

// The same RK4 step by Boost.Odeint, through the same evalF.
void BM_OdeintRK4Step(benchmark::State& state) {
  a3::setThreadCount(1);
  auto sys = unitCloth(static_cast<int>(state.range(0)));
  using RK4 =
      odeint::runge_kutta4<a3::State, double, a3::State, double, odeint::vector_space_algebra>;
  RK4 rk4;
  a3::State x = sys->state();
  double t = 0.0;
  auto f = [&](const a3::State& X, a3::State& dXdt, double time) { sys->evalF(X, time, dXdt); };
  long steps = 0;
  for (auto _ : state) {
    rk4.do_step(f, x, t, kSmallStep);
    t += kSmallStep;
    if (++steps % kResetEvery == 0) {
      state.PauseTiming();
      x = sys->state();
      state.ResumeTiming();
    }
  }
  state.counters["particles"] = sys->particleCount();
}

void BM_OurRK4Step(benchmark::State& state) {
  a3::setThreadCount(1);
  auto sys = unitCloth(static_cast<int>(state.range(0)));
  auto rk4 = a3::findStepper('r')->make();
  long steps = 0;
  for (auto _ : state) {
    rk4->takeStep(*sys, kSmallStep);
    if (++steps % kResetEvery == 0) {
      state.PauseTiming();
      sys->reset();
      state.ResumeTiming();
    }
  }
  state.counters["particles"] = sys->particleCount();
}

// The implicit step where it is meant to run: h = 1/60 on the 81 × 81 cloth (and others),
// with the iterations of its linear solver.
void BM_ImplicitStepAt60Hz(benchmark::State& state) {
  a3::setThreadCount(1);
  const a3::StepperInfo* info = a3::findStepper('i');
  if (!info) {
    state.SkipWithError("no implicit stepper (letter i) registered");
    return;
  }
  auto sys = unitCloth(static_cast<int>(state.range(0)));
  auto stepper = info->make();
  long linear = 0, steps = 0;
  for (auto _ : state) {
    stepper->takeStep(*sys, 1.0 / 60);
    sys->projectState();
    linear += stepper->lastStep().linearIterations;
    ++steps;
  }
  state.counters["particles"] = sys->particleCount();
  state.counters["linear_iterations/step"] = static_cast<double>(linear) / steps;
}

}  // namespace

BENCHMARK(BM_Step)->Apply(everyStepperAndSize);
BENCHMARK(BM_OurRK4Step)->Arg(15)->Arg(64)->Arg(128)->ArgName("n");
BENCHMARK(BM_OdeintRK4Step)->Arg(15)->Arg(64)->Arg(128)->ArgName("n");
BENCHMARK(BM_ImplicitStepAt60Hz)->Arg(15)->Arg(81)->Arg(128)->ArgName("n");

BENCHMARK_MAIN();
