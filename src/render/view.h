#pragma once
// The camera's matrices, built with Eigen (no GLU): the renderer loads them with glLoadMatrixd,
// and picking and tests project points with the very same matrices.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "scene/camera.h"

namespace a3::render {

/// Where the camera is and what it sees, for an image of width × height pixels.
struct View {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        ///< world → eye
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  ///< eye → clip
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();             ///< camera position (world)
  Eigen::Vector3d target = Eigen::Vector3d::Zero();          ///< the point it looks at
  int width = 1;
  int height = 1;
  int left = 0;  ///< the picture's left edge in the framebuffer (a panel beside it), pixels
};

/// Position of the orbit camera: target + distance (cos p sin y, sin p, cos p cos y).
Eigen::Vector3d orbitEye(const CameraSpec& camera);

/// World → eye for a camera at eye looking at target with +y up (gluLookAt's matrix).
Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up);

/// Eye → clip for a vertical field of view fovy (degrees) (gluPerspective's matrix):
/// f = cot(fovy/2); [f/a 0 0 0; 0 f 0 0; 0 0 (n+f)/(n-f) 2nf/(n-f); 0 0 -1 0].
Eigen::Matrix4d perspective(double fovyDegrees, double aspect, double zNear, double zFar);

/// The lowest pitch (degrees) at which the orbit camera's eye stays above the floor y = floorY
/// by 5% of its distance: target_y + d sin p >= floorY + 0.05 d.
double lowestPitch(const CameraSpec& camera, double floorY);

/// The orbit camera's view of a width × height image; near and far planes scale with distance.
View makeView(const CameraSpec& camera, int width, int height);

/// Pixel coordinates (x right, y down from the top-left corner, pixel centres at +0.5) of a
/// world point, or nothing when it lies behind the camera.
std::optional<Eigen::Vector2d> projectToPixel(const View& view, const Eigen::Vector3d& p);

/// The world-space unit direction of the ray from the eye through pixel (x, y).
Eigen::Vector3d rayThroughPixel(const View& view, double x, double y);

/// Mouse picking: the column of points whose projection is nearest to pixel (x, y), at most
/// radius pixels away, skipping those with skip[i] set (pinned particles); -1 when none is.
int pickPoint(const View& view, const Eigen::Matrix3Xd& points, const std::vector<bool>& skip,
              double x, double y, double radius);

/// Where the ray through pixel (x, y) meets the plane through p0 with normal n (the mouse
/// spring's target); nothing when the plane is edge-on or behind the camera.
std::optional<Eigen::Vector3d> pointOnPlane(const View& view, double x, double y,
                                            const Eigen::Vector3d& p0, const Eigen::Vector3d& n);

}  // namespace a3::render
