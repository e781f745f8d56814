#pragma once
// The primitives of collision between the elements of a triangle mesh: the closest points of a
// point and a triangle and of two segments, and the moments at which a point and a triangle
// or two segments moving linearly over a step touch (continuous collision detection).

#include <Eigen/Core>
#include <optional>

namespace a3 {

/// The closest point of triangle abc to p, as barycentric weights (w_a, w_b, w_c): q = w_a a +
/// w_b b + w_c c, each in [0, 1], summing to 1. A degenerate triangle gives its closest edge.
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// The closest points of segments p1 q1 and p2 q2 as their parameters (s, t) in [0, 1]²:
/// p1 + s (q1 - p1) and p2 + t (q2 - p2).
Eigen::Vector2d closestOnSegments(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                  const Eigen::Vector3d& p2, const Eigen::Vector3d& q2);

/// The times t in [0, 1], ascending, at which four points moving linearly from x0[k] to x1[k]
/// are coplanar: the roots of the cubic f(t) = ((x_1 - x_0) × (x_2 - x_0)) · (x_3 - x_0).
/// Returns how many (at most 3), or -1 when f vanishes identically (the points stay in one
/// plane: parallel edges, motion within the plane).
int coplanarTimes(const Eigen::Vector3d x0[4], const Eigen::Vector3d x1[4], double times[3]);

/// A contact found over a step: its time in [0, 1], the weights of the four points (those of
/// the second side negated, so that Σ w_k x_k is the separation vector of the two sides and
/// Σ w_k = 0), and the unit normal, oriented so that the separation at the start is along +n.
struct Impact {
  double t = 0;
  Eigen::Vector4d w = Eigen::Vector4d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
};

/// When the four stay coplanar, the start, the end and the closest approach of the start's
/// closest points are the moments examined.
/// The first moment point x[0] meets triangle x[1] x[2] x[3] (closer than `eps`) while all four
/// move linearly from x0 to x1, or nothing. Weights (1, -w_a, -w_b, -w_c).
std::optional<Impact> vertexTriangleImpact(const Eigen::Vector3d x0[4], const Eigen::Vector3d x1[4],
                                           double eps);
/// The first moment segment x[0] x[1] meets segment x[2] x[3] (closer than `eps`), or nothing.
/// Weights (1 - s, s, -(1 - t), -t).
std::optional<Impact> edgeEdgeImpact(const Eigen::Vector3d x0[4], const Eigen::Vector3d x1[4],
                                     double eps);

}  // namespace a3
