// The cost of self-collision: one step of a 64 x 64 cloth (RK4 at h = 0.0025, below its stable
// step of about 0.003 at this size; one thread) with and without a selfCollision effect, in two
// situations, each timed side by side (the two simulations step in turn within one benchmark,
// on the thread's CPU clock):
//  - cloth: the default cloth scene (pinned at two corners, swinging) with the effect the heap
//    and the drape use (a seventh of the grid spacing) added; after 1 s, not folded onto itself.
//    The goal: with it, at most twice the step without.
//  - heap: the heap scene from its folded state (after 2 s): the dense worst case.
// A third simulation steps alongside with the same effect but its normal-cone culling off
// (SelfCollisionParams::cull). Counters: with_ms and without_ms a step, ratio = with / without,
// unculled_ratio the same for the third; a step of the one with: contacts (pairs pushed and
// impacts answered), passes over the candidate pairs, and the surface's patches the first pass
// tested (active_patches, of patches); the most candidate pairs a pass took to its exact tests
// in a step, per vertex and edge (candidates_per_element; a projection gives up past 64 over its
// passes), and the same for the entries of the hashes scanned (scanned_per_element).

#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "a3/parallel.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "projections/self_collision.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
#include "systems/cloth_system.h"
#include "thread_clock.h"

namespace {

constexpr int kN = 64;
constexpr double kStep = 0.0025;
// Back to the starting state every kResetEvery steps (outside the timing), so that every run
// times the same stretch of the motion.
constexpr int kResetEvery = 50;

using a3::bench::threadSeconds;

/// The scene at n = 64, with its selfCollision effect or without; the cloth scene gets the
/// heap's (a seventh of the grid spacing).
a3::SceneSpec specOf(bool heap, bool with, bool cull = true) {
  a3::SceneOptions o;
  o.clothSize = kN;
  a3::SceneSpec spec = a3::findScene(heap ? "heap" : "cloth")->spec(o);
  spec.remove<a3::SelfCollisionParams>();
  if (with) {
    const a3::ClothParams* cloth = spec.system.get_if<a3::ClothParams>();
    a3::SelfCollisionParams p;
    p.thickness = 0.14 * cloth->width / (cloth->n - 1);
    p.cull = cull;
    spec.add(p);
  }
  return spec;
}

/// The state of the scene (with self-collision) after `seconds`, computed once per scene.
const a3::State& startState(bool heap) {
  static const auto make = [](bool h) {
    a3::Scene scene = a3::buildScene(specOf(h, true));
    a3::Simulation sim(std::move(scene.system), a3::findStepper('r')->make(), kStep);
    sim.advance(std::lround((h ? 2.0 : 1.0) / kStep));
    return sim.system().state();
  };
  static const a3::State cloth = make(false), folded = make(true);
  return heap ? folded : cloth;
}

struct Run {
  explicit Run(bool heap, bool with, bool cull = true)
      : scene(a3::buildScene(specOf(heap, with, cull))),
        time(heap ? 2.0 : 1.0),
        sim(std::move(scene.system), a3::findStepper('r')->make(), kStep) {
    sim.system().setState(startState(heap), time);
    auto& sys = static_cast<a3::MechanicalSystem&>(sim.system());
    collision = sys.findProjection<a3::SelfCollision>();
  }
  a3::Scene scene;
  double time;
  a3::Simulation sim;
  const a3::SelfCollision* collision = nullptr;
};

// range(0) = 1: the folded heap; 0: the swinging cloth.
void BM_SelfCollisionCost(benchmark::State& state) {
  a3::setThreadCount(1);
  const bool heap = state.range(0) != 0;
  const a3::State& start = startState(heap);
  Run with(heap, true), without(heap, false), unculled(heap, true, false);
  double tWith = 0, tWithout = 0, tUnculled = 0;
  long steps = 0, contacts = 0, passes = 0, active = 0, patches = 0, candidates = 0, scanned = 0;
  for (auto _ : state) {
    const double t0 = threadSeconds();
    if (!with.sim.step()) state.SkipWithError("diverged with self-collision");
    const double t1 = threadSeconds();
    if (!without.sim.step()) state.SkipWithError("diverged without self-collision");
    const double t2 = threadSeconds();
    if (!unculled.sim.step()) state.SkipWithError("diverged with self-collision unculled");
    const double t3 = threadSeconds();
    tWith += t1 - t0;
    tWithout += t2 - t1;
    tUnculled += t3 - t2;
    const a3::SelfCollision::Stats stats = with.collision->lastStats();
    contacts += stats.proximity + stats.impacts;
    passes += stats.passes;
    active += stats.activePatches;
    candidates = std::max(candidates, stats.candidates / std::max(stats.passes, 1));
    scanned = std::max(scanned, stats.scanned / std::max(stats.passes, 1));
    patches = stats.patches;
    if (++steps % kResetEvery == 0) {
      state.PauseTiming();
      with.sim.system().setState(start, with.time);
      without.sim.system().setState(start, without.time);
      unculled.sim.system().setState(start, unculled.time);
      state.ResumeTiming();
    }
  }
  state.SetLabel(heap ? "heap, folded (2 s)" : "cloth, swinging (1 s)");
  state.counters["with_ms"] = 1e3 * tWith / std::max(steps, 1L);
  state.counters["without_ms"] = 1e3 * tWithout / std::max(steps, 1L);
  state.counters["ratio"] = tWith / std::max(tWithout, 1e-300);
  state.counters["unculled_ratio"] = tUnculled / std::max(tWithout, 1e-300);
  state.counters["contacts"] = static_cast<double>(contacts) / std::max(steps, 1L);
  state.counters["passes"] = static_cast<double>(passes) / std::max(steps, 1L);
  state.counters["active_patches"] = static_cast<double>(active) / std::max(steps, 1L);
  state.counters["patches"] = static_cast<double>(patches);
  const std::size_t elements = with.collision->edges().size() + with.sim.system().particleCount();
  state.counters["candidates_per_element"] = static_cast<double>(candidates) / elements;
  state.counters["scanned_per_element"] = static_cast<double>(scanned) / elements;
}

BENCHMARK(BM_SelfCollisionCost)->Arg(0)->Arg(1)->ArgName("heap")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
