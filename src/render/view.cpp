#include "view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace a3::render {

namespace {
constexpr double kPi = 3.14159265358979323846;
double radians(double degrees) { return degrees * kPi / 180.0; }
}  // namespace

Eigen::Vector3d orbitEye(const CameraSpec& c) {
  const double yaw = radians(c.yaw), pitch = radians(c.pitch);
  return c.target + c.distance * Eigen::Vector3d(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                                 std::cos(pitch) * std::cos(yaw));
}

Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up) {
  // Rows of the rotation are the camera's axes in world coordinates: s (right), u (up), -f.
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m.block<3, 1>(0, 3) = -m.block<3, 3>(0, 0) * eye;
  return m;
}

Eigen::Matrix4d perspective(double fovyDegrees, double aspect, double zNear, double zFar) {
  const double f = 1.0 / std::tan(radians(fovyDegrees) / 2.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (zNear + zFar) / (zNear - zFar);
  m(2, 3) = 2.0 * zNear * zFar / (zNear - zFar);
  m(3, 2) = -1.0;
  return m;
}

double lowestPitch(const CameraSpec& c, double floorY) {
  const double d = std::max(c.distance, 1e-9);
  const double s = std::clamp((floorY - c.target.y()) / d + 0.05, -1.0, 1.0);
  return std::asin(s) * 180.0 / kPi;
}

View makeView(const CameraSpec& camera, int width, int height) {
  View v;
  v.width = std::max(width, 1);
  v.height = std::max(height, 1);
  v.eye = orbitEye(camera);
  v.target = camera.target;
  // Straight up or down, +y is no longer a usable up vector: fall back to the yaw's forward.
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  if (std::abs(std::cos(radians(camera.pitch))) < 1e-6)
    up = Eigen::Vector3d(-std::sin(radians(camera.yaw)), 0, -std::cos(radians(camera.yaw)));
  v.view = lookAt(v.eye, camera.target, up);
  const double d = std::max(camera.distance, 1e-3);
  v.projection = perspective(camera.fovy, double(v.width) / v.height, 0.02 * d, 50.0 * d);
  return v;
}

std::optional<Eigen::Vector2d> projectToPixel(const View& v, const Eigen::Vector3d& p) {
  const Eigen::Vector4d clip = v.projection * v.view * p.homogeneous();
  if (!(clip.w() > 0.0)) return std::nullopt;
  // Normalized device coordinates in [-1, 1], then the viewport (y flipped to go down).
  const double xn = clip.x() / clip.w(), yn = clip.y() / clip.w();
  return Eigen::Vector2d((xn + 1.0) * 0.5 * v.width, (1.0 - yn) * 0.5 * v.height);
}

Eigen::Vector3d rayThroughPixel(const View& v, double x, double y) {
  const double xn = 2.0 * x / v.width - 1.0, yn = 1.0 - 2.0 * y / v.height;
  // A point on the far side of the near plane in clip space, back to the world.
  const Eigen::Matrix4d inv = (v.projection * v.view).inverse();
  const Eigen::Vector4d w = inv * Eigen::Vector4d(xn, yn, 1.0, 1.0);
  return (w.head<3>() / w.w() - v.eye).normalized();
}

int pickPoint(const View& view, const Eigen::Matrix3Xd& points, const std::vector<bool>& skip,
              double x, double y, double radius) {
  int best = -1;
  double bestDistance = radius;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    if (i < Eigen::Index(skip.size()) && skip[i]) continue;
    const auto p = projectToPixel(view, points.col(i));
    if (!p) continue;
    const double d = (*p - Eigen::Vector2d(x, y)).norm();
    if (d <= bestDistance) bestDistance = d, best = int(i);
  }
  return best;
}

std::optional<Eigen::Vector3d> pointOnPlane(const View& view, double x, double y,
                                            const Eigen::Vector3d& p0, const Eigen::Vector3d& n) {
  const Eigen::Vector3d ray = rayThroughPixel(view, x, y);
  const double facing = n.dot(ray);
  if (std::abs(facing) < 1e-9) return std::nullopt;
  // eye + s ray lies on the plane n·(p - p0) = 0.
  const double s = n.dot(p0 - view.eye) / facing;
  if (!(s > 0)) return std::nullopt;
  return view.eye + s * ray;
}

}  // namespace a3::render
