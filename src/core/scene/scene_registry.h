#pragma once
// Scene name → built-in scene. Drives --system, the `t` key's cycle and the snapshot tests.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "a3/particle_system.h"
#include "scene/camera.h"
#include "scene/scene_spec.h"

namespace a3 {

/// Settings a user can give on the command line that builders honour.
struct SceneOptions {
  std::optional<int> clothSize;  ///< grid size n of cloth scenes (--size N)
};

/// What a scene builder makes: the system, where the camera starts, a solver that suits it.
struct Scene {
  std::unique_ptr<ParticleSystem> system;
  CameraSpec camera;
  char solver = 'r';
  double stepSize = 0.01;
  SceneSpec spec;  ///< what it was built from (--print-scene, the `d` key)
};

struct SceneInfo {
  std::string_view name;
  std::string_view description;
  SceneSpec (*spec)(const SceneOptions&);  ///< the scene as data
  Scene (*make)(const SceneOptions&);      ///< buildScene(spec(options))
};

/// Every built-in scene, in the `t` key's order.
const std::vector<SceneInfo>& scenes();
const SceneInfo* findScene(std::string_view name);
/// "simple, pendulum, chain, cloth, …": for error messages and help.
std::string sceneNames();

}  // namespace a3
