#pragma once
// The point of a triangle nearest to a given point.

#include <Eigen/Core>

namespace a3 {

/// The barycentric coordinates (β_a, β_b, β_c), β ≥ 0, Σ β = 1, of the point of triangle
/// (a, b, c) nearest to p: argmin over the triangle of |β_a a + β_b b + β_c c - p|.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace a3
