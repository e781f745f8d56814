#pragma once
// Whether two triangles intersect, by sign predicates alone (no tolerance, no broad phase): the
// check the self-collision tests hold the cloth to. Touching counts as intersecting.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace a3::test {

/// The sign of the volume ((b - a) × (c - a)) · (d - a): which side of plane abc d is on.
inline int orient3d(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    const Eigen::Vector3d& d) {
  const double v = (b - a).cross(c - a).dot(d - a);
  return (v > 0) - (v < 0);
}

/// The sign of the area (b - a) × (c - a) in the plane.
inline int orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double v = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  return (v > 0) - (v < 0);
}

/// Segments pq and rs of the plane meet (touching included).
inline bool segmentsMeet2d(const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                           const Eigen::Vector2d& r, const Eigen::Vector2d& s) {
  const int o1 = orient2d(p, q, r), o2 = orient2d(p, q, s);
  const int o3 = orient2d(r, s, p), o4 = orient2d(r, s, q);
  if (o1 * o2 > 0 || o3 * o4 > 0) return false;
  if (o1 == 0 && o2 == 0) {  // collinear: their extents overlap
    for (int a = 0; a < 2; ++a)
      if (std::max(p[a], q[a]) < std::min(r[a], s[a]) ||
          std::max(r[a], s[a]) < std::min(p[a], q[a]))
        return false;
  }
  return true;
}

/// p inside or on triangle abc of the plane.
inline bool insideTriangle2d(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const int o1 = orient2d(a, b, p), o2 = orient2d(b, c, p), o3 = orient2d(c, a, p);
  return (o1 >= 0 && o2 >= 0 && o3 >= 0) || (o1 <= 0 && o2 <= 0 && o3 <= 0);
}

/// Segment e0 e1 meets triangle abc (not coplanar with it): its ends' signed distances d0, d1
/// to the plane are not of one strict sign, and the point where it crosses the plane,
/// P = e0 + d0 / (d0 - d1) (e1 - e0), lies inside or on the triangle (its three sub-triangles
/// with the edges have normals along n). The crossing point rather than signs of nearly
/// vanishing volumes: a nearly coplanar edge crosses far from a triangle that is far from it.
inline bool segmentMeetsTriangle(const Eigen::Vector3d& e0, const Eigen::Vector3d& e1,
                                 const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double d0 = n.dot(e0 - a), d1 = n.dot(e1 - a);
  if ((d0 > 0 && d1 > 0) || (d0 < 0 && d1 < 0) || (d0 == 0 && d1 == 0)) return false;
  const Eigen::Vector3d P = e0 + d0 / (d0 - d1) * (e1 - e0);
  return n.dot((b - a).cross(P - a)) >= 0 && n.dot((c - b).cross(P - b)) >= 0 &&
         n.dot((a - c).cross(P - c)) >= 0;
}

/// Triangles p and q intersect: an edge of one meets the other, or, when they lie in one plane,
/// their projections onto it overlap.
inline bool trianglesIntersect(const Eigen::Vector3d p[3], const Eigen::Vector3d q[3]) {
  bool coplanar = true;
  for (int k = 0; k < 3; ++k) coplanar = coplanar && orient3d(p[0], p[1], p[2], q[k]) == 0;
  if (coplanar) {
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    int drop = 0;  // the axis the plane's normal points along most: project it away
    n.cwiseAbs().maxCoeff(&drop);
    const int u = (drop + 1) % 3, v = (drop + 2) % 3;
    Eigen::Vector2d P[3], Q[3];
    for (int k = 0; k < 3; ++k) {
      P[k] = Eigen::Vector2d(p[k][u], p[k][v]);
      Q[k] = Eigen::Vector2d(q[k][u], q[k][v]);
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (segmentsMeet2d(P[i], P[(i + 1) % 3], Q[j], Q[(j + 1) % 3])) return true;
    return insideTriangle2d(P[0], Q[0], Q[1], Q[2]) || insideTriangle2d(Q[0], P[0], P[1], P[2]);
  }
  for (int k = 0; k < 3; ++k) {
    if (segmentMeetsTriangle(p[k], p[(k + 1) % 3], q[0], q[1], q[2])) return true;
    if (segmentMeetsTriangle(q[k], q[(k + 1) % 3], p[0], p[1], p[2])) return true;
  }
  return false;
}

}  // namespace a3::test
