#include "silhouette_edges.h"

#include <algorithm>
#include <utility>

namespace a3::render {

void SilhouetteEdges::buildAdjacency(const std::vector<Eigen::Vector3i>& triangles) {
  triangles_ = triangles;
  // Every triangle's three edges, keyed by (low end, high end), sorted so that the two sides
  // of an interior edge lie next to each other.
  std::vector<std::array<int, 3>> sides;
  sides.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), int(t)});
    }
  std::sort(sides.begin(), sides.end());
  edges_.clear();
  for (std::size_t s = 0; s < sides.size();) {
    const bool shared =
        s + 1 < sides.size() && sides[s + 1][0] == sides[s][0] && sides[s + 1][1] == sides[s][1];
    edges_.push_back({sides[s][0], sides[s][1], sides[s][2], shared ? sides[s + 1][2] : -1});
    // An edge of three or more triangles (not in a3's meshes) counts its first two.
    s += shared ? 2 : 1;
    while (s < sides.size() && sides[s][0] == edges_.back()[0] && sides[s][1] == edges_.back()[1])
      ++s;
  }
  facing_.resize(triangles.size());
}

void SilhouetteEdges::find(const Eigen::Matrix3Xd& points,
                           const std::vector<Eigen::Vector3i>& triangles,
                           const Eigen::Vector3d& eye, std::vector<unsigned>& out) {
  if (triangles != triangles_) buildAdjacency(triangles);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Eigen::Vector3d a = points.col(triangles[t][0]);
    const Eigen::Vector3d n =
        (points.col(triangles[t][1]) - a).cross(points.col(triangles[t][2]) - a);
    facing_[t] = n.dot(eye - a) > 0;
  }
  out.clear();
  for (const auto& e : edges_)
    if (e[3] < 0 || facing_[std::size_t(e[2])] != facing_[std::size_t(e[3])]) {
      out.push_back(unsigned(e[0]));
      out.push_back(unsigned(e[1]));
    }
}

}  // namespace a3::render
