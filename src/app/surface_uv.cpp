#include "surface_uv.h"

namespace a3::app {

std::optional<Eigen::Matrix2Xd> surfaceCoordinates(const ParticleSystem& system) {
  Eigen::Matrix2Xd uv = system.surfaceCoordinates();
  if (uv.cols() != system.particleCount()) return std::nullopt;
  return uv;
}

}  // namespace a3::app
