#pragma once
// Where a scene's camera starts: plain data (the renderer makes the matrices).

#include <Eigen/Core>

namespace a3 {

/// An orbit camera: it looks at target from distance, turned by yaw about +y and raised by
/// pitch (both in degrees), with a vertical field of view of fovy degrees.
struct CameraSpec {
  Eigen::Vector3d target = Eigen::Vector3d(0, 0, 0);
  double distance = 5.0;
  double yaw = 0.0;
  double pitch = 15.0;
  double fovy = 45.0;
};

}  // namespace a3
