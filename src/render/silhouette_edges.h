#pragma once
// The edges where a triangle mesh ends on screen, for anti-aliasing its outline by drawing them
// as smoothed lines over it: the boundary edges (one triangle) and the edges between a
// triangle that faces the eye and one that faces away (a fold's outline).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace a3::render {

class SilhouetteEdges {
 public:
  /// The silhouette edges of the triangles over points seen from eye, as index pairs into
  /// points (two ints an edge), in `out`. Triangle t faces the eye when
  /// ((x_b - x_a) × (x_c - x_a)) · (eye - x_a) > 0. The edges' adjacency is built on the first
  /// call and again only when the triangles change.
  void find(const Eigen::Matrix3Xd& points, const std::vector<Eigen::Vector3i>& triangles,
            const Eigen::Vector3d& eye, std::vector<unsigned>& out);

 private:
  void buildAdjacency(const std::vector<Eigen::Vector3i>& triangles);

  std::vector<Eigen::Vector3i> triangles_;  ///< the triangles the adjacency is for
  /// Each edge once: its ends and its one or two triangles (the second -1 on the boundary).
  std::vector<std::array<int, 4>> edges_;
  std::vector<char> facing_;  ///< per triangle, scratch
};

}  // namespace a3::render
