// The cost of self-collision: one step of the heap scene's 64 x 64 cloth (RK4 at h = 0.0025,
// below its stable step of about 0.003 at this size; one thread) with and without its selfCollision
// effect, from the same folded state (the heap after 2 s), side by side. The goal: with it,
// at most twice the step without.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "a3/parallel.h"
#include "a3/scene_builder.h"
#include "a3/scene_registry.h"
#include "a3/self_collision.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"

namespace {

constexpr int kN = 64;
constexpr double kStep = 0.0025;
// Back to the folded state every kResetEvery steps (outside the timing), so that every run
// times the same stretch of the heap.
constexpr int kResetEvery = 50;

/// The heap at n = 64 after 2 s (with self-collision), computed once.
const a3::State& foldedState() {
  static const a3::State folded = [] {
    a3::SceneOptions o;
    o.clothSize = kN;
    a3::Scene scene = a3::findScene("heap")->make(o);
    a3::Simulation sim(std::move(scene.system), a3::findStepper('r')->make(), kStep);
    sim.advance(std::lround(2.0 / kStep));
    return sim.system().state();
  }();
  return folded;
}

// range(0) = 1 with self-collision, 0 without.
void BM_HeapStep(benchmark::State& state) {
  a3::setThreadCount(1);
  const bool with = state.range(0) != 0;
  a3::SceneOptions o;
  o.clothSize = kN;
  a3::SceneSpec spec = a3::findScene("heap")->spec(o);
  if (!with)
    spec.effects.erase(std::remove_if(spec.effects.begin(), spec.effects.end(),
                                      [](const a3::EffectSpec& e) {
                                        return e.get_if<a3::SelfCollisionParams>() != nullptr;
                                      }),
                       spec.effects.end());
  a3::Scene scene = a3::buildScene(spec);
  const double h = kStep;
  const a3::State& folded = foldedState();
  scene.system->setState(folded, 2.0);
  a3::Simulation sim(std::move(scene.system), a3::findStepper('r')->make(), h);
  const auto& sys = static_cast<const a3::MechanicalSystem&>(sim.system());
  const a3::SelfCollision* sc =
      const_cast<a3::MechanicalSystem&>(sys).findConstraint<a3::SelfCollision>();
  long steps = 0, contacts = 0;
  for (auto _ : state) {
    if (!sim.step()) state.SkipWithError("the heap diverged");
    if (sc) contacts += sc->lastStats().proximity + sc->lastStats().impacts;
    if (++steps % kResetEvery == 0) {
      state.PauseTiming();
      sim.system().setState(folded, 2.0);
      state.ResumeTiming();
    }
  }
  state.SetLabel(with ? "with self-collision" : "without");
  state.counters["particles"] = sys.particleCount();
  state.counters["contacts/step"] = static_cast<double>(contacts) / std::max(steps, 1L);
}

BENCHMARK(BM_HeapStep)->Arg(0)->Arg(1)->ArgName("self")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
