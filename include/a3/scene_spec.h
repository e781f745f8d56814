#pragma once
// A scene as data: which system with which parameters, which effects, camera, solver.
// Parsed from and printed to JSON (scene_json.h); built into a simulation (scene_builder.h).

#include <map>
#include <optional>
#include <string>
#include <variant>

#include "a3/camera.h"
#include "a3/chain_system.h"
#include "a3/cloth_system.h"
#include "a3/jelly_system.h"
#include "a3/pendulum_system.h"
#include "a3/wind.h"

namespace a3 {

struct SimpleParams {
  Eigen::Vector3d start = Eigen::Vector3d(1, 0, 0);
};

/// Gravity, drag and spring constants live in each system's parameters (a zero means the
/// effect is absent); a scene file lists them under "effects".
using SystemParams =
    std::variant<SimpleParams, PendulumParams, ChainParams, ClothParams, JellyParams>;

struct SphereParams {
  Eigen::Vector3d center = Eigen::Vector3d(0, 0, 0);
  double radius = 0.5;
  double thickness = 0.03;  ///< particles stop this far outside the surface
};

struct FloorParams {
  double height = -1.5;
};

struct SceneSpec {
  std::string name;
  std::string description;
  SystemParams system;
  std::optional<WindParams> wind;
  std::optional<SphereParams> sphere;
  std::optional<FloorParams> floor;
  CameraSpec camera;
  char solver = 'r';
  double stepSize = 0.01;
  /// The largest step at which each explicit solver keeps the scene stable at its default size,
  /// as measured (make stability); solvers not listed are not known to fail. The window leaves a
  /// solver that would explode here for the scene's own, and divergence messages quote it.
  std::map<char, double> stableSteps;
};

/// The system type's name in scene files: "simple", "pendulum", "chain", "cloth", "jelly".
std::string systemType(const SystemParams& p);

}  // namespace a3
