#pragma once
// The (u, v) coordinates of a system's surface, for the checker texture and the OBJ export.

#include <Eigen/Core>
#include <optional>

#include "a3/particle_system.h"

namespace a3::app {

/// For a cloth, particle (row i, column j) of the n × n grid gets (u, v) = (j, i) / (n - 1):
/// the unit square over the cloth at rest, so the texture shows how it has stretched and
/// sheared since. Nothing for a system without such a parameterization.
std::optional<Eigen::Matrix2Xd> surfaceCoordinates(const ParticleSystem& system);

}  // namespace a3::app
