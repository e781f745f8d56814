#include "a3/scene_registry.h"

#include "a3/chain_system.h"
#include "a3/cloth_system.h"
#include "a3/pendulum_system.h"
#include "a3/simple_system.h"

namespace a3 {

namespace {
Scene makeSimple(const SceneOptions&) {
  Scene s;
  s.system = std::make_unique<SimpleSystem>();
  s.camera.distance = 4.0;
  s.camera.pitch = 10.0;
  s.solver = 'r';
  s.stepSize = 0.05;
  return s;
}
Scene makePendulum(const SceneOptions&) {
  Scene s;
  s.system = std::make_unique<PendulumSystem>();
  s.camera.target = Eigen::Vector3d(0, 0.3, 0);
  s.camera.distance = 4.0;
  return s;
}
Scene makeChain(const SceneOptions&) {
  Scene s;
  s.system = std::make_unique<ChainSystem>();
  s.camera.target = Eigen::Vector3d(0.2, 0, 0);
  s.camera.distance = 5.0;
  s.camera.pitch = 10.0;
  return s;
}
Scene makeCloth(const SceneOptions& o) {
  ClothParams p;
  p.n = o.clothSize;
  Scene s;
  s.system = std::make_unique<ClothSystem>(p);
  s.camera.target = Eigen::Vector3d(0, 0, 0);
  s.camera.distance = 5.0;
  s.camera.yaw = 30.0;
  s.camera.pitch = 15.0;
  return s;
}
}  // namespace

const std::vector<SceneInfo>& scenes() {
  static const std::vector<SceneInfo> table = {
      {"simple", "one particle circling the origin: f(X) = (-y, x, 0)", makeSimple},
      {"pendulum", "a particle on a spring under gravity and drag", makePendulum},
      {"chain", "four particles joined by springs, one end fixed", makeChain},
      {"cloth", "an n x n mass-spring cloth pinned at two corners", makeCloth},
  };
  return table;
}

const SceneInfo* findScene(std::string_view name) {
  for (const SceneInfo& s : scenes())
    if (s.name == name) return &s;
  return nullptr;
}

std::string sceneNames() {
  std::string out;
  for (const SceneInfo& s : scenes()) {
    if (!out.empty()) out += ", ";
    out += s.name;
  }
  return out;
}

}  // namespace a3
