#pragma once
// SceneSpec → a running scene: the system with exactly the effects the spec names.

#include "scene/scene_registry.h"

namespace a3 {

/// Builds the scene; throws std::invalid_argument when the parameters cannot make a system.
Scene buildScene(const SceneSpec& spec);

/// The `d` key: removes the system's wind, or adds it (the spec's, else a default breeze).
/// Returns whether wind now blows; a system that is not mechanical has none (false).
bool toggleWind(ParticleSystem& system, const SceneSpec& spec);

/// The arrow keys: moves the system's sphere by delta; false when there is no sphere.
bool moveSphere(ParticleSystem& system, const Eigen::Vector3d& delta);

}  // namespace a3
