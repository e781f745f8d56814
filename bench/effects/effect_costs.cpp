// Only what a scene calls for costs time: evalF of the default cloth against scenes that list
// their effects, with and without wind.

#include <benchmark/benchmark.h>

#include "a3/mechanical_system.h"
#include "forces/wind.h"
#include "scene/scene_builder.h"
#include "scene/scene_json.h"
#include "scene/scene_registry.h"

namespace {

a3::SceneSpec listed(bool wind) {
  std::string json = R"({"system": {"type": "cloth", "n": 15},
    "effects": [{"type": "gravity", "g": 9.8}, {"type": "drag", "k": 0.02},
                {"type": "springs", "structural": 40, "shear": 20, "flex": 10})";
  if (wind) json += R"(, {"type": "wind"})";
  return a3::parseScene(json + "]}", "listed.json");
}

void evalF(benchmark::State& state, const a3::SceneSpec& spec) {
  const a3::Scene scene = a3::buildScene(spec);
  const a3::State X = scene.system->state();
  a3::State dX(X.size());
  for (auto _ : state) {
    scene.system->evalF(X, 0.5, dX);
    benchmark::DoNotOptimize(dX.data());
    benchmark::ClobberMemory();
  }
}

void BM_DefaultCloth(benchmark::State& s) { evalF(s, a3::findScene("cloth")->spec({})); }
void BM_ListedSpringsGravityDrag(benchmark::State& s) { evalF(s, listed(false)); }
void BM_ListedPlusWind(benchmark::State& s) { evalF(s, listed(true)); }

/// Wind alone: its own cost, to compare with the difference of the two above.
void BM_WindAlone(benchmark::State& state) {
  const a3::Scene scene = a3::buildScene(listed(true));
  const auto& cloth = dynamic_cast<const a3::MechanicalSystem&>(*scene.system);
  const a3::Wind& wind = *cloth.find<a3::Wind>();
  const a3::State X = scene.system->state();
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, cloth.particleCount());
  for (auto _ : state) {
    wind.addForces(a3::positions(X), a3::velocities(X), 0.5, a3::Points(f.data(), 3, f.cols()));
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
}

BENCHMARK(BM_DefaultCloth);
BENCHMARK(BM_ListedSpringsGravityDrag);
BENCHMARK(BM_ListedPlusWind);
BENCHMARK(BM_WindAlone);

}  // namespace

BENCHMARK_MAIN();
