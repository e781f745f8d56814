#pragma once
// What the simple system shows besides its particle: the exact circle, the drift from it, and a
// view wide enough for the spiral.

#include <optional>
#include <vector>

#include "a3/particle_system.h"
#include "scene/camera.h"

namespace a3::app {

/// The exact trajectory of the simple system (a circle of radius r0 = |x(0)| about z), as a
/// closed polyline; empty for any other system.
std::vector<Eigen::Vector3d> exactOrbit(const ParticleSystem& system);

/// |x| - r0 for the simple system (0 for the exact flow; Euler's grows as r0 (1 + h²)^(n/2)),
/// nothing for any other system.
std::optional<double> radiusDrift(const ParticleSystem& system);

/// The camera moved back (never nearer than it is) until a sphere round its target through
/// every point fits in the view with a margin: distance >= R / sin(0.8 fovy / 2).
CameraSpec fitToPoints(const CameraSpec& camera, const std::vector<Eigen::Vector3d>& points);

}  // namespace a3::app
