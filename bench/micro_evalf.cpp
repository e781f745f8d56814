// evalF of the n×n cloth, n = 8 … 256: springs per second on one thread and on several, and
// the plain scalar loop over an array of springs as the baseline the kernel must beat.

#include <benchmark/benchmark.h>

#include <random>

#include "a3/parallel.h"
#include "forces/springs.h"
#include "scalar_springs.h"
#include "systems/cloth_system.h"

namespace {

// A cloth of n×n particles (total mass 1) in a generic, slightly crumpled state.
struct Fixture {
  explicit Fixture(int n) : cloth(params(n)) {
    X = cloth.state();
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    for (Eigen::Index k = 0; k < X.size(); ++k) X[k] += u(rng);
    f.resize(X.size());
    springs = cloth.find<a3::Springs>();
  }
  static a3::ClothParams params(int n) {
    a3::ClothParams p = a3::ClothParams::classic();
    p.n = n;
    p.mass = 1.0;
    return p;
  }
  a3::ClothSystem cloth;
  a3::State X, f;
  const a3::Springs* springs;
};

void setCounters(benchmark::State& state, const Fixture& fx) {
  state.counters["springs"] = fx.springs->size();
  state.counters["springs/s"] = benchmark::Counter(static_cast<double>(fx.springs->size()),
                                                   benchmark::Counter::kIsIterationInvariantRate);
}

// The whole derivative: dx/dt = v, dv/dt = M⁻¹ (gravity + drag + springs).
void BM_ClothEvalF(benchmark::State& state) {
  Fixture fx(static_cast<int>(state.range(0)));
  const int before = a3::threadCount();
  a3::setThreadCount(static_cast<int>(state.range(1)));
  for (auto _ : state) {
    fx.cloth.evalF(fx.X, 0.0, fx.f);
    benchmark::DoNotOptimize(fx.f.data());
    benchmark::ClobberMemory();
  }
  a3::setThreadCount(before);
  setCounters(state, fx);
  state.counters["threads"] = static_cast<double>(state.range(1));
}

// The springs alone (Springs::addForces, serial: MechanicalSystem splits evalF over threads),
// the kernel of the targets.
void BM_SpringForces(benchmark::State& state) {
  Fixture fx(static_cast<int>(state.range(0)));
  const int before = a3::threadCount();
  a3::setThreadCount(static_cast<int>(state.range(1)));
  const a3::State& X = fx.X;
  const a3::ConstPoints x = a3::positions(X);
  a3::Points f = a3::velocities(fx.f);
  for (auto _ : state) {
    f.setZero();
    fx.springs->addForces(x, x, 0.0, f);
    benchmark::DoNotOptimize(fx.f.data());
    benchmark::ClobberMemory();
  }
  a3::setThreadCount(before);
  setCounters(state, fx);
  state.counters["threads"] = static_cast<double>(state.range(1));
}

// Baseline: one loop over an array of {i, j, rest, k} structs, scattering into f.
void BM_ScalarSpringLoop(benchmark::State& state) {
  Fixture fx(static_cast<int>(state.range(0)));
  const a3::bench::ScalarSprings scalar(*fx.springs);
  const int particles = fx.cloth.particleCount();
  for (auto _ : state) {
    scalar.forces(fx.X.data(), fx.f.data(), particles);
    benchmark::DoNotOptimize(fx.f.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, fx);
}

// One thread: rates per CPU second of this thread ("on one core", whatever else runs).
void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {8, 16, 32, 64, 128, 256}) b->Args({n, 1});
  b->ArgNames({"n", "threads"});
}
// Two threads: rates per wall-clock second, to compare with the line above.
void sizesTwoThreads(benchmark::internal::Benchmark* b) {
  for (int n : {8, 16, 32, 64, 128, 256}) b->Args({n, 2});
  b->ArgNames({"n", "threads"})->UseRealTime();
}

}  // namespace

BENCHMARK(BM_ClothEvalF)->Apply(sizes);
BENCHMARK(BM_ClothEvalF)->Apply(sizesTwoThreads);
BENCHMARK(BM_SpringForces)->Apply(sizes);
BENCHMARK(BM_ScalarSpringLoop)->Apply(sizes);

BENCHMARK_MAIN();
