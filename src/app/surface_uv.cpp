#include "surface_uv.h"

#include "systems/cloth_system.h"

namespace a3::app {

std::optional<Eigen::Matrix2Xd> surfaceCoordinates(const ParticleSystem& system) {
  const auto* cloth = dynamic_cast<const ClothSystem*>(&system);
  if (!cloth || cloth->n() < 2) return std::nullopt;
  const int n = cloth->n();
  Eigen::Matrix2Xd uv(2, cloth->particleCount());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      uv.col(cloth->indexOf(i, j)) << double(j) / (n - 1), double(i) / (n - 1);
  return uv;
}

}  // namespace a3::app
