#include "a3/geometry.h"

namespace a3 {

void computeVertexNormals(const Eigen::Matrix3Xd& points,
                          const std::vector<Eigen::Vector3i>& triangles,
                          Eigen::Matrix3Xd& normals) {
  normals.setZero(3, points.cols());
  for (const Eigen::Vector3i& tri : triangles) {
    const Eigen::Vector3d a = points.col(tri[0]);
    // (b - a) × (c - a) is the face normal scaled by twice the face's area.
    const Eigen::Vector3d n = (points.col(tri[1]) - a).cross(points.col(tri[2]) - a);
    for (int k = 0; k < 3; ++k) normals.col(tri[k]) += n;
  }
  for (Eigen::Index i = 0; i < normals.cols(); ++i) {
    const double len = normals.col(i).norm();
    if (len > 0.0) normals.col(i) /= len;
  }
}

}  // namespace a3
