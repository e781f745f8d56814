// The sphere's projection on the drape (15 x 15) lying on it after 6 s: the particles alone,
// with the triangles' pass, and with the sphere moved away from the cloth; and a whole step of
// the drape for scale.

#include <benchmark/benchmark.h>

#include <string>

#include "a3/mechanical_system.h"
#include "a3/parallel.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "projections/sphere_collider.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"

namespace {

// The drape after 6 s, its sphere and its state.
struct Draped {
  a3::Simulation sim;
  a3::MechanicalSystem& cloth;
  a3::SphereCollider& sphere;
};

Draped drape() {
  a3::Scene scene = a3::findScene("drape")->make({});
  auto& cloth = dynamic_cast<a3::MechanicalSystem&>(*scene.system);
  auto& sphere = *cloth.findProjection<a3::SphereCollider>();
  a3::Simulation sim(std::move(scene.system), a3::findStepper(scene.solver)->make(),
                     scene.stepSize);
  sim.advance(static_cast<long>(6.0 / scene.stepSize));
  return {std::move(sim), cloth, sphere};
}

// range(0): 0 the particles alone, 1 with the triangles; 2 and 3 the same with the sphere 10
// away from the cloth.
void BM_SphereProjection(benchmark::State& state) {
  a3::setThreadCount(1);
  Draped d = drape();
  const bool triangles = state.range(0) % 2 == 1, away = state.range(0) >= 2;
  if (!triangles) d.sphere.keepOut({}, {});
  if (away) d.sphere.setCenter(Eigen::Vector3d(10, 0, 0));
  const a3::State start = d.cloth.state();
  a3::State X = start;
  const int n = d.cloth.particleCount();
  for (auto _ : state) {
    X = start;  // the same contact every time
    d.sphere.project(a3::Points(X.data(), 3, n), a3::Points(X.data() + 3 * n, 3, n),
                     a3::ConstPoints(start.data(), 3, n), 6.0, 0.01);
    benchmark::DoNotOptimize(X.data());
  }
  state.SetLabel(std::string(triangles ? "particles and triangles" : "particles") +
                 (away ? ", sphere away" : ""));
}
BENCHMARK(BM_SphereProjection)->DenseRange(0, 3);

// One RK4 step of the drape at h = 0.01 with its projections, for scale.
void BM_DrapeStep(benchmark::State& state) {
  a3::setThreadCount(1);
  Draped d = drape();
  for (auto _ : state) d.sim.step();
}
BENCHMARK(BM_DrapeStep);

}  // namespace

BENCHMARK_MAIN();
