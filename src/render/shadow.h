#pragma once
// A planar shadow: the matrix that flattens the scene onto the floor along the light.

#include <Eigen/Core>

namespace a3::render {

/// Projects every point p onto the plane y = floorY along the direction towardLight (from the
/// floor up to a light at infinity, towardLight.y() > 0):
///   p' = p - L (p_y - y0) / L_y,
/// as the homogeneous matrix M = (π·L) I - L πᵀ with π = (0, 1, 0, -y0) and L = (L, 0).
Eigen::Matrix4d planarShadow(const Eigen::Vector3d& towardLight, double floorY);

/// The direction of the light that casts the floor's shadows: high above, a little to the left
/// and in front, so a shadow lies nearly under what casts it and shows its height.
Eigen::Vector3d shadowLight();

}  // namespace a3::render
