#include "projections/collision_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace a3 {

namespace {

using Eigen::Vector3d;

double clamp01(double x) { return std::min(1.0, std::max(0.0, x)); }

/// The point at fraction t of the way from a to b.
Vector3d lerp(const Vector3d& a, const Vector3d& b, double t) { return a + t * (b - a); }

/// Σ_k w_k x_k over the four points.
Vector3d combine(const Eigen::Vector4d& w, const Vector3d x[4]) {
  return w[0] * x[0] + w[1] * x[1] + w[2] * x[2] + w[3] * x[3];
}

/// Orients n so that the separation at the start, Σ w_k x0_k, lies along +n; a start within
/// the plane takes the opposite of the end's separation (the side it crossed from).
Vector3d orient(Vector3d n, const Eigen::Vector4d& w, const Vector3d x0[4], const Vector3d x1[4]) {
  const double s0 = combine(w, x0).dot(n);
  if (s0 < 0 || (s0 == 0 && combine(w, x1).dot(n) > 0)) n = -n;
  return n;
}

/// The times to look for a contact at when the four points stay coplanar (coplanarTimes gave
/// -1): the start, the end, and the moment the separation Σ w_k x_k(t) of the start's closest
/// points (weights w), linear in t, is shortest, t* = -d0 · Δd / |Δd|².
int coplanarCandidates(const Eigen::Vector4d& w, const Vector3d x0[4], const Vector3d x1[4],
                       double times[3]) {
  const Vector3d d0 = combine(w, x0), dd = combine(w, x1) - d0;
  int m = 0;
  times[m++] = 0;
  const double len2 = dd.squaredNorm();
  if (len2 > 0) {
    const double t = -d0.dot(dd) / len2;
    if (t > 0 && t < 1) times[m++] = t;
  }
  times[m++] = 1;
  return m;
}

}  // namespace

Vector3d closestOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                           const Vector3d& c) {
  // The Voronoi regions of the vertices, the edges and the face, in the dot products of the
  // edges ab, ac with a p, b p, c p (Ericson, Real-Time Collision Detection, 5.1.5).
  const Vector3d ab = b - a, ac = c - a;
  const Vector3d ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  // The signed areas (times twice the area) of p's projection with each edge: barycentrics.
  const double vc = d1 * d4 - d3 * d2;
  const double vb = d5 * d2 - d1 * d6;
  const double va = d3 * d6 - d5 * d4;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double s = d1 / (d1 - d3);  // on ab: q = a + s ab
    return {1 - s, s, 0};
  }
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double s = d2 / (d2 - d6);  // on ac: q = a + s ac
    return {1 - s, 0, s};
  }
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));  // on bc: q = b + s (c - b)
    return {0, 1 - s, s};
  }
  const double sum = va + vb + vc;
  if (sum > 0 && std::isfinite(sum)) return {va / sum, vb / sum, vc / sum};
  // A degenerate triangle (no area): the closest of its edges.
  Vector3d best(1, 0, 0);
  double bestD = (p - a).squaredNorm();
  const Vector3d* v[3] = {&a, &b, &c};
  for (int e = 0; e < 3; ++e) {
    const Vector3d& u = *v[e];
    const Vector3d& w = *v[(e + 1) % 3];
    const double len2 = (w - u).squaredNorm();
    const double s = len2 > 0 ? clamp01((p - u).dot(w - u) / len2) : 0.0;
    const double d = (p - lerp(u, w, s)).squaredNorm();
    if (d < bestD) {
      bestD = d;
      best.setZero();
      best[e] = 1 - s;
      best[(e + 1) % 3] = s;
    }
  }
  return best;
}

Eigen::Vector2d closestOnSegments(const Vector3d& p1, const Vector3d& q1, const Vector3d& p2,
                                  const Vector3d& q2) {
  // Minimize |r + s d1 - t d2|² over [0, 1]²: the unconstrained normal equations
  // [a -b; b -e] (s, t) = (-c, -f) give s = (b f - c e) / (a e - b²), clamped; then t is the best
  // for that s, t = (b s + f) / e, and when t clamps, s is the best for the clamped t.
  const Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (a <= 0 && e <= 0) return {0, 0};
  if (a <= 0) return {0, clamp01(f / e)};
  const double c = d1.dot(r);
  if (e <= 0) return {clamp01(-c / a), 0};
  const double b = d1.dot(d2);
  const double denom = a * e - b * b;  // >= 0; 0 for parallel segments
  double s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = clamp01(-c / a);
  } else if (t > 1) {
    t = 1;
    s = clamp01((b - c) / a);
  }
  return {s, t};
}

int coplanarTimes(const Vector3d x0[4], const Vector3d x1[4], double times[3]) {
  // With a = x_1 - x_0, b = x_2 - x_0, c = x_3 - x_0 at the start and da, db, dc their changes
  // over the step, f(t) = ((a + t da) × (b + t db)) · (c + t dc) = k0 + k1 t + k2 t² + k3 t³.
  const Vector3d a = x0[1] - x0[0], b = x0[2] - x0[0], c = x0[3] - x0[0];
  const Vector3d da = (x1[1] - x0[1]) - (x1[0] - x0[0]);
  const Vector3d db = (x1[2] - x0[2]) - (x1[0] - x0[0]);
  const Vector3d dc = (x1[3] - x0[3]) - (x1[0] - x0[0]);
  const Vector3d ab = a.cross(b), mixed = da.cross(b) + a.cross(db), dadb = da.cross(db);
  const double k0 = ab.dot(c);
  const double k1 = mixed.dot(c) + ab.dot(dc);
  const double k2 = dadb.dot(c) + mixed.dot(dc);
  const double k3 = dadb.dot(dc);
  const double scale = std::max({std::abs(k0), std::abs(k1), std::abs(k2), std::abs(k3)});
  if (!std::isfinite(scale)) return 0;
  // f vanishes identically (to round-off of its terms, lengths L cubed): the points stay in one
  // plane (parallel edges, motion within the plane).
  const double length = std::max({a.norm(), b.norm(), c.norm(), da.norm(), db.norm(), dc.norm()});
  if (!(scale > 1e-13 * length * length * length)) return -1;
  auto f = [&](double t) { return ((k3 * t + k2) * t + k1) * t + k0; };
  // f is monotone between the roots of f'(t) = 3 k3 t² + 2 k2 t + k1: cut [0, 1] there and
  // bisect each piece whose ends differ in sign.
  double cuts[4] = {0, 0, 0, 1};
  int m = 1;
  const double qa = 3 * k3, qb = 2 * k2, qc = k1;
  if (std::abs(qa) > 1e-14 * scale) {
    const double disc = qb * qb - 4 * qa * qc;
    if (disc > 0) {
      const double sq = std::sqrt(disc);
      // The root of larger magnitude without cancellation, the other from their product c/a.
      const double q = -0.5 * (qb + std::copysign(sq, qb));
      double r1 = q / qa, r2 = q != 0 ? qc / q : r1;
      if (r1 > r2) std::swap(r1, r2);
      if (r1 > 0 && r1 < 1) cuts[m++] = r1;
      if (r2 > 0 && r2 < 1 && r2 != r1) cuts[m++] = r2;
    }
  } else if (std::abs(qb) > 1e-14 * scale) {
    const double r = -qc / qb;
    if (r > 0 && r < 1) cuts[m++] = r;
  }
  cuts[m++] = 1;
  int count = 0;
  double fl = f(cuts[0]);
  if (fl == 0) times[count++] = 0;
  for (int k = 0; k + 1 < m; ++k) {
    double lo = cuts[k], hi = cuts[k + 1];
    const double fr = f(hi);
    if (fr == 0) {
      if (count == 0 || times[count - 1] != hi) times[count++] = hi;
    } else if ((fl < 0) != (fr < 0) && fl != 0) {
      // Bisection to the resolution of doubles on [lo, hi] (at most ~60 halvings).
      double flo = fl;
      for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double fm = f(mid);
        if ((fm < 0) == (flo < 0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      times[count++] = 0.5 * (lo + hi);
    }
    fl = fr;
    if (count == 3) break;
  }
  return count;
}

std::optional<Impact> vertexTriangleImpact(const Vector3d x0[4], const Vector3d x1[4], double eps) {
  double times[3];
  int roots = coplanarTimes(x0, x1, times);
  if (roots < 0) {
    const Vector3d b0 = closestOnTriangle(x0[0], x0[1], x0[2], x0[3]);
    roots = coplanarCandidates(Eigen::Vector4d(1, -b0[0], -b0[1], -b0[2]), x0, x1, times);
  }
  for (int r = 0; r < roots; ++r) {
    const double t = times[r];
    Vector3d x[4];
    for (int k = 0; k < 4; ++k) x[k] = lerp(x0[k], x1[k], t);
    const Vector3d bary = closestOnTriangle(x[0], x[1], x[2], x[3]);
    const Vector3d q = bary[0] * x[1] + bary[1] * x[2] + bary[2] * x[3];
    if ((x[0] - q).squaredNorm() > eps * eps) continue;
    Impact hit;
    hit.t = t;
    hit.w = Eigen::Vector4d(1, -bary[0], -bary[1], -bary[2]);
    // The triangle's normal at the moment of contact, (x_b - x_a) × (x_c - x_a) / |…|.
    Vector3d n = (x[2] - x[1]).cross(x[3] - x[1]);
    if (!(n.norm() > 0)) continue;  // a degenerate triangle at that moment: no face to meet
    hit.n = orient(n.normalized(), hit.w, x0, x1);
    return hit;
  }
  return std::nullopt;
}

std::optional<Impact> edgeEdgeImpact(const Vector3d x0[4], const Vector3d x1[4], double eps) {
  double times[3];
  int roots = coplanarTimes(x0, x1, times);
  if (roots < 0) {
    const Eigen::Vector2d st0 = closestOnSegments(x0[0], x0[1], x0[2], x0[3]);
    roots = coplanarCandidates(Eigen::Vector4d(1 - st0[0], st0[0], -(1 - st0[1]), -st0[1]), x0, x1,
                               times);
  }
  for (int r = 0; r < roots; ++r) {
    const double t = times[r];
    Vector3d x[4];
    for (int k = 0; k < 4; ++k) x[k] = lerp(x0[k], x1[k], t);
    const Eigen::Vector2d st = closestOnSegments(x[0], x[1], x[2], x[3]);
    Impact hit;
    hit.t = t;
    hit.w = Eigen::Vector4d(1 - st[0], st[0], -(1 - st[1]), -st[1]);
    if (combine(hit.w, x).squaredNorm() > eps * eps) continue;
    // The common normal of the two edges at contact, (x_1 - x_0) × (x_3 - x_2) / |…|; for
    // parallel edges, the start's separation without its part along the edges.
    Vector3d n = (x[1] - x[0]).cross(x[3] - x[2]);
    if (!(n.squaredNorm() > 1e-20 * (x[1] - x[0]).squaredNorm() * (x[3] - x[2]).squaredNorm())) {
      const Vector3d e = (x[1] - x[0]).normalized();
      n = combine(hit.w, x0);
      n -= n.dot(e) * e;
    }
    if (!(n.norm() > 0)) continue;
    hit.n = orient(n.normalized(), hit.w, x0, x1);
    return hit;
  }
  return std::nullopt;
}

}  // namespace a3
