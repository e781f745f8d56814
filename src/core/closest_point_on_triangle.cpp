#include "a3/closest_point_on_triangle.h"

#include <Eigen/Geometry>

namespace a3 {

// The nearest point lies in one of seven regions of the triangle's plane: a vertex, an edge,
// or the inside. With e = b - a, f = c - a and the projections of p - a, p - b, p - c on e
// and f, each region is told by signs of those dot products (the edges' and vertices'
// half-spaces) and of the signed areas of the sub-triangles the point's projection makes.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e = b - a, f = c - a;
  const Eigen::Vector3d pa = p - a;
  const double ea = e.dot(pa), fa = f.dot(pa);
  if (ea <= 0 && fa <= 0) return {1, 0, 0};  // behind a on both edges from a
  const Eigen::Vector3d pb = p - b;
  const double eb = e.dot(pb), fb = f.dot(pb);
  if (eb >= 0 && fb <= eb) return {0, 1, 0};  // beyond b
  // Signed areas (times |e × f|²) of the sub-triangles opposite c, b and a.
  const double areaC = ea * fb - eb * fa;
  if (areaC <= 0 && ea >= 0 && eb <= 0) {  // over edge ab: a + s e, s = (p - a)·e / |e|²
    const double s = ea / (ea - eb);
    return {1 - s, s, 0};
  }
  const Eigen::Vector3d pc = p - c;
  const double ec = e.dot(pc), fc = f.dot(pc);
  if (fc >= 0 && ec <= fc) return {0, 0, 1};  // beyond c
  const double areaB = ec * fa - ea * fc;
  if (areaB <= 0 && fa >= 0 && fc <= 0) {  // over edge ac: a + s f
    const double s = fa / (fa - fc);
    return {1 - s, 0, s};
  }
  const double areaA = eb * fc - ec * fb;
  if (areaA <= 0 && fb - eb >= 0 && ec - fc >= 0) {  // over edge bc: b + s (c - b)
    const double s = (fb - eb) / ((fb - eb) + (ec - fc));
    return {0, 1 - s, s};
  }
  const double total = areaA + areaB + areaC;
  if (!(total > 0)) return {1, 0, 0};  // a degenerate triangle that no test above placed
  // Inside: the barycentric coordinates are the sub-triangles' shares of the area.
  return {areaA / total, areaB / total, areaC / total};
}

}  // namespace a3
