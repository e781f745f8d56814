#include "shadow.h"

namespace a3::render {

Eigen::Matrix4d planarShadow(const Eigen::Vector3d& towardLight, double floorY) {
  const Eigen::Vector4d plane(0, 1, 0, -floorY);
  const Eigen::Vector4d light(towardLight.x(), towardLight.y(), towardLight.z(), 0);
  return plane.dot(light) * Eigen::Matrix4d::Identity() - light * plane.transpose();
}

Eigen::Vector3d shadowLight() { return Eigen::Vector3d(-0.2, 1.0, 0.25).normalized(); }

}  // namespace a3::render
