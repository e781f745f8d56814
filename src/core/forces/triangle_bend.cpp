#include "forces/triangle_bend.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "a3/force_jacobian.h"

namespace a3 {

namespace {
constexpr double kTiny = 1e-24;  // |n|² below this: a triangle without area, θ undefined

void requireNonNegative(const char* field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("triangle bend: ") + field + ": found " +
                                std::to_string(value) + ", expected a finite number >= 0");
}

struct DirectedEdge {
  int lo, hi;     // the edge's particles, lo < hi
  int from, opp;  // the triangle lists it from → (the other end); opp its third particle
  int triangle;
  bool operator<(const DirectedEdge& o) const {
    return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : triangle < o.triangle;
  }
};
}  // namespace

// θ = atan2((n_1 × n_2)·ê, n_1·n_2) and its gradient (Bridson, Marino and Fedkiw 2003, with
// the sign of this θ): with h_1 = |n_1| / |e| the height of x_1 over the edge,
//   ∂θ/∂x_1 = -|e| n_1 / |n_1|² = -n̂_1 / h_1,   ∂θ/∂x_2 = -|e| n_2 / |n_2|²,
//   ∂θ/∂x_3 = -[(x_1 - x_4)·ê n_1 / |n_1|² + (x_2 - x_4)·ê n_2 / |n_2|²],
//   ∂θ/∂x_4 = +[(x_1 - x_3)·ê n_1 / |n_1|² + (x_2 - x_3)·ê n_2 / |n_2|²];
// they sum to zero (translations) and are orthogonal to rotations about any axis.
struct TriangleBend::Angle {
  double theta = 0.0;
  Eigen::Vector3d g[4];  // ∂θ/∂x_1 … ∂θ/∂x_4
};

TriangleBend::Angle TriangleBend::angleOf(const int* p, ConstPoints x) {
  Angle A;
  const Eigen::Vector3d x1 = x.col(p[0]), x2 = x.col(p[1]), x3 = x.col(p[2]), x4 = x.col(p[3]);
  const Eigen::Vector3d e = x4 - x3;
  const Eigen::Vector3d n1 = (x1 - x3).cross(x1 - x4), n2 = (x2 - x4).cross(x2 - x3);
  const double q1 = n1.squaredNorm(), q2 = n2.squaredNorm(), le = e.norm();
  if (!(q1 > kTiny && q2 > kTiny && le > 0)) {
    for (auto& g : A.g) g.setZero();
    return A;
  }
  const Eigen::Vector3d ue = e / le;
  A.theta = std::atan2(n1.cross(n2).dot(ue), n1.dot(n2));
  const Eigen::Vector3d m1 = n1 / q1, m2 = n2 / q2;
  A.g[0] = -le * m1;
  A.g[1] = -le * m2;
  A.g[2] = -((x1 - x4).dot(ue) * m1 + (x2 - x4).dot(ue) * m2);
  A.g[3] = (x1 - x3).dot(ue) * m1 + (x2 - x3).dot(ue) * m2;
  return A;
}

TriangleBend::TriangleBend(const std::vector<Eigen::Vector3i>& triangles,
                           const Eigen::Matrix3Xd& rest, double stiffness, double damping)
    : damping_(damping) {
  requireNonNegative("stiffness", stiffness);
  requireNonNegative("damping", damping);
  std::vector<DirectedEdge> edges;
  edges.reserve(3 * triangles.size());
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const Eigen::Vector3i& t = triangles[k];
    for (int c = 0; c < 3; ++c)
      if (t[c] < 0 || t[c] >= rest.cols())
        throw std::invalid_argument("triangle bend: triangle " + std::to_string(k) +
                                    " names particle " + std::to_string(t[c]) + ", expected 0.." +
                                    std::to_string(rest.cols() - 1));
    for (int c = 0; c < 3; ++c) {
      const int a = t[c], b = t[(c + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), a, t[(c + 2) % 3], static_cast<int>(k)});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t s = 0; s < edges.size();) {
    std::size_t e = s + 1;
    while (e < edges.size() && edges[e].lo == edges[s].lo && edges[e].hi == edges[s].hi) ++e;
    const std::string name =
        "edge (" + std::to_string(edges[s].lo) + ", " + std::to_string(edges[s].hi) + ")";
    if (e - s > 2)
      throw std::invalid_argument("triangle bend: " + name + " is shared by " +
                                  std::to_string(e - s) + " triangles, expected at most 2");
    if (e - s == 2) {
      const DirectedEdge &A = edges[s], &B = edges[s + 1];
      if (A.from == B.from)
        throw std::invalid_argument("triangle bend: triangles " + std::to_string(A.triangle) +
                                    " and " + std::to_string(B.triangle) + " list " + name +
                                    " in the same direction, expected opposite orientations");
      // A lists x_3 → x_4: (x_1, x_3, x_4) and (x_2, x_4, x_3) as in triangle_bend.h.
      const int x3 = A.from, x4 = A.from == A.lo ? A.hi : A.lo;
      Hinge h{{A.opp, B.opp, x3, x4}, 0.0, 0.0};
      const Eigen::Vector3d d = rest.col(x4) - rest.col(x3);
      const double area1 =
          0.5 * (rest.col(A.opp) - rest.col(x3)).cross(rest.col(A.opp) - rest.col(x4)).norm();
      const double area2 =
          0.5 * (rest.col(B.opp) - rest.col(x4)).cross(rest.col(B.opp) - rest.col(x3)).norm();
      if (!(area1 + area2 > 0))
        throw std::invalid_argument("triangle bend: the triangles at " + name +
                                    " have no area at rest");
      h.k = stiffness * 3.0 * d.squaredNorm() / (area1 + area2);
      h.rest = angleOf(h.p, ConstPoints(rest.data(), 3, rest.cols())).theta;
      hinge_.push_back(h);
    }
    s = e;
  }
}

std::array<int, 4> TriangleBend::particles(int k) const {
  const Hinge& h = hinge_[k];
  return {h.p[0], h.p[1], h.p[2], h.p[3]};
}

double TriangleBend::angle(ConstPoints x, int k) const { return angleOf(hinge_[k].p, x).theta; }

std::array<Eigen::Vector3d, 4> TriangleBend::gradient(ConstPoints x, int k) const {
  const Angle A = angleOf(hinge_[k].p, x);
  return {A.g[0], A.g[1], A.g[2], A.g[3]};
}

void TriangleBend::addForces(ConstPoints x, ConstPoints v, double, Points f) const {
  for (const Hinge& h : hinge_) addHingeForce(h, angleOf(h.p, x), v, f);
}

double TriangleBend::potentialEnergy(ConstPoints x, double) const {
  double u = 0.0;
  for (const Hinge& h : hinge_) {
    const double c = angleOf(h.p, x).theta - h.rest;
    u += 0.5 * h.k * c * c;
  }
  return u;
}

void TriangleBend::addJacobians(ConstPoints x, ConstPoints, double, ForceJacobian& J) const {
  if (J.recording()) {
    recordPattern(J);
    return;
  }
  for (const Hinge& h : hinge_) addHingeJacobian(h, angleOf(h.p, x), J);
}

// One angle per hinge for both.
void TriangleBend::addForcesAndJacobians(ConstPoints x, ConstPoints v, double t, Points f,
                                         ForceJacobian& J) const {
  if (J.recording()) {
    addForces(x, v, t, f);
    recordPattern(J);
    return;
  }
  for (const Hinge& h : hinge_) {
    const Angle A = angleOf(h.p, x);
    addHingeForce(h, A, v, f);
    addHingeJacobian(h, A, J);
  }
}

void TriangleBend::recordPattern(ForceJacobian& J) const {
  const Eigen::Matrix3d zero = Eigen::Matrix3d::Zero();
  for (const Hinge& h : hinge_)
    for (int i = 0; i < 4; ++i)
      for (int j = i; j < 4; ++j)
        J.addSymmetric(h.p[i], h.p[j], zero, damping_ != 0 ? &zero : nullptr);
}

// F_k = -(k_e (θ - θ_0) + k_d θ̇) ∂θ/∂x_k, θ̇ = Σ_k ∂θ/∂x_k · v_k
void TriangleBend::addHingeForce(const Hinge& h, const Angle& A, ConstPoints v, Points f) const {
  double s = h.k * (A.theta - h.rest);
  if (damping_ != 0) {
    double rate = 0.0;
    for (int c = 0; c < 4; ++c) rate += A.g[c].dot(v.col(h.p[c]));
    s += damping_ * h.k * rate;
  }
  for (int c = 0; c < 4; ++c) f.col(h.p[c]) -= s * A.g[c];
}

// ∂F_i/∂x_j = -k_e (∇_i θ ∇_j θᵀ + (θ - θ_0) ∇_i ∇_j θ). The second term is indefinite (θ's
// Hessian has eigenvalues of both signs) and vanishes at the rest angle; we drop it and keep
// the Gauss-Newton part -k_e ∇_i θ ∇_j θᵀ, whose negation is positive semidefinite (rank one
// per hinge), so the implicit system matrix stays positive definite. Exact at the rest angle,
// it understates the stiffness of a strongly bent hinge, which implicit Euler then meets a
// step late (its force is still exact).
// The damper's ∂F/∂v = -k_d ∇θ ∇θᵀ is exact; its ∂F/∂x (in θ̇ ∇∇θ and ∂θ̇/∂x, zero at rest)
// is left out, as Baraff and Witkin do.
void TriangleBend::addHingeJacobian(const Hinge& h, const Angle& A, ForceJacobian& J) const {
  // Blocks (i, j), j >= i; (j, i) is the transpose.
  for (int i = 0; i < 4; ++i)
    for (int j = i; j < 4; ++j) {
      const Eigen::Matrix3d K = -h.k * (A.g[i] * A.g[j].transpose());
      const Eigen::Matrix3d D = damping_ * K;
      J.addSymmetric(h.p[i], h.p[j], K, damping_ != 0 ? &D : nullptr);
    }
}

}  // namespace a3
