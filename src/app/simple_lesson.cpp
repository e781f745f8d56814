#include "simple_lesson.h"

#include <algorithm>
#include <cmath>

namespace a3::app {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::vector<Eigen::Vector3d> exactOrbit(const ParticleSystem& system) {
  std::vector<Eigen::Vector3d> orbit;
  if (!system.exactPositions(0.0)) return orbit;
  const int segments = 128;
  for (int k = 0; k < segments; ++k)
    orbit.push_back(system.exactPositions(2 * kPi * k / segments)->col(0));
  return orbit;
}

std::optional<double> radiusDrift(const ParticleSystem& system) {
  const std::optional<Eigen::Matrix3Xd> exact = system.exactPositions(0.0);
  if (!exact) return std::nullopt;
  const Eigen::Vector3d x = system.particlePositions(system.state()).col(0);
  const Eigen::Vector3d x0 = exact->col(0);
  // The radius about the z axis (the flow rotates about it).
  return x.head<2>().norm() - x0.head<2>().norm();
}

CameraSpec fitToPoints(const CameraSpec& camera, const std::vector<Eigen::Vector3d>& points) {
  double radius = 0;
  for (const Eigen::Vector3d& p : points) radius = std::max(radius, (p - camera.target).norm());
  CameraSpec fitted = camera;
  const double halfAngle = 0.8 * 0.5 * camera.fovy * kPi / 180.0;
  fitted.distance = std::max(camera.distance, radius / std::sin(halfAngle));
  return fitted;
}

}  // namespace a3::app
