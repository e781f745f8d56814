#include "projections/sphere_collider.h"

#include <algorithm>
#include <cmath>

#include "a3/mechanical_system.h"
#include "projections/collision_geometry.h"
#include "projections/coulomb_friction.h"
#include "scene/effect_type.h"

namespace a3 {

namespace {
// Sweeps of the triangles' pass at most per projection: a push moves the neighbours'
// triangles too, so a few Gauss-Seidel sweeps settle a patch that straddles the sphere.
constexpr int kTriangleSweeps = 4;
}  // namespace

SphereCollider::SphereCollider(const Eigen::Vector3d& center, double radius, double thickness,
                               double friction)
    : center_(center), radius_(radius), thickness_(thickness), friction_(friction) {}

void SphereCollider::keepOut(std::vector<Eigen::Vector3i> triangles,
                             Eigen::VectorXd inverseMasses) {
  triangles_ = std::move(triangles);
  inverseMass_ = std::move(inverseMasses);
}

void SphereCollider::project(Points x, Points v, ConstPoints start, double, double) const {
  const double reach = radius_ + thickness_;
  // A particle on the surface (up to round-off of the last projection) is in contact too:
  // its inward velocity goes, so that one at rest stays at rest.
  const double contact = reach * (1 + 1e-12);
  const bool started = start.cols() == x.cols();
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Eigen::Vector3d d = x.col(i) - center_;
    const double dist2 = d.squaredNorm();
    if (dist2 > contact * contact) continue;
    const double dist = std::sqrt(dist2);
    // At the very centre any direction is outward: take +y.
    const Eigen::Vector3d n = dist > 0 ? Eigen::Vector3d(d / dist) : Eigen::Vector3d::UnitY();
    if (dist < reach) x.col(i) = center_ + reach * n;
    const double vn = v.col(i).dot(n);
    v.col(i) -= std::min(vn, 0.0) * n;
    if (friction_ == 0) continue;
    Eigen::Vector3d vi = v.col(i);
    const bool stuck = applyCoulombFriction(vi, n, friction_, std::max(-vn, 0.0));
    v.col(i) = vi;
    // Static friction held it for the whole step: it is where it began, projected onto the
    // surface, x ← c + (r + δ) (x_start - c)/|x_start - c|, so that a particle at rest on a
    // slope gentler than μ stays at rest whatever the stepper moved it by. (A sliding one
    // keeps the step's position: an error of μ Δv_n h / 2 a step, first order.)
    if (stuck && started) {
      const Eigen::Vector3d s = start.col(i) - center_;
      const double sd = s.norm();
      if (sd > 0) x.col(i) = center_ + (reach / sd) * s;
    }
  }
  if (triangles_.empty()) return;
  // The triangles lie in the particles' bounding box: none reaches the sphere when the box
  // is farther than r + δ/2 from its centre (one cheap pass when the cloth is away from it).
  const Eigen::Vector3d lo = x.rowwise().minCoeff(), hi = x.rowwise().maxCoeff();
  const double clear = surfaceClearance();
  if ((center_.cwiseMax(lo).cwiseMin(hi) - center_).squaredNorm() < clear * clear)
    pushTrianglesOut(x, v);
}

// Each triangle whose nearest point p = Σ β_k x_k to the centre is closer than R = r + δ/2
// moves its vertices along n = (p - c)/|p - c| by Δx_k = λ w_k β_k n, with
// λ = (R - |p - c|) / Σ β_j² w_j, so that the point at β moves out by exactly R - |p - c|
// and the vertices share the push by their weights in p and their inverse masses (pins do not
// move). The normal velocity of p, v_p·n with v_p = Σ β_k v_k, is removed the same way when
// it points inward. R leaves the particles, kept at r + δ, δ/2 for the triangles' sag between
// them (ρ²/2r for a triangle of circumradius ρ on the sphere): a cloth lying on the sphere is
// left alone, and the pass acts where a triangle straddles the sphere between its vertices.
void SphereCollider::pushTrianglesOut(Points x, Points v) const {
  const double clear = surfaceClearance();
  for (int sweep = 0; sweep < kTriangleSweeps; ++sweep) {
    bool moved = false;
    for (const Eigen::Vector3i& t : triangles_) {
      const Eigen::Vector3d a = x.col(t[0]), b = x.col(t[1]), c = x.col(t[2]);
      // The triangle lies within ρ = max_k |x_k - g| of its centroid g: far ones go first.
      const Eigen::Vector3d g = (a + b + c) / 3.0;
      const double rho2 =
          std::max({(a - g).squaredNorm(), (b - g).squaredNorm(), (c - g).squaredNorm()});
      const double reachG = clear + std::sqrt(rho2);
      if ((g - center_).squaredNorm() >= reachG * reachG) continue;
      const Eigen::Vector3d beta = closestOnTriangle(center_, a, b, c);
      const Eigen::Vector3d d = beta[0] * a + beta[1] * b + beta[2] * c - center_;
      const double dist = d.norm();
      if (dist >= clear) continue;
      const Eigen::Vector3d w(inverseMass_[t[0]], inverseMass_[t[1]], inverseMass_[t[2]]);
      const double share = (beta.array().square() * w.array()).sum();
      if (!(share > 0)) continue;  // every vertex it moves is pinned
      Eigen::Vector3d n;
      if (dist > 0) {
        n = d / dist;
      } else {  // the centre on the triangle: out along its normal
        n = (b - a).cross(c - a);
        n = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitY();
      }
      const double lambda = (clear - dist) / share;
      const double vn = beta[0] * v.col(t[0]).dot(n) + beta[1] * v.col(t[1]).dot(n) +
                        beta[2] * v.col(t[2]).dot(n);
      const double mu = std::max(-vn, 0.0) / share;
      for (int k = 0; k < 3; ++k) {
        x.col(t[k]) += (lambda * w[k] * beta[k]) * n;
        v.col(t[k]) += (mu * w[k] * beta[k]) * n;
      }
      moved = true;
    }
    if (!moved) break;
  }
}

double SphereCollider::violation(ConstPoints x) const {
  const double reach = radius_ + thickness_;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    worst = std::max(worst, reach - (x.col(i) - center_).norm());
  return worst;
}

void SphereCollider::describe(Geometry& out) const { out.spheres.push_back({center_, radius_}); }

void SphereCollider::describeContacts(ConstPoints x, std::vector<Contact>& out) const {
  // The projection leaves a particle it held at r + δ up to round-off: a relative slack.
  const double reach = (radius_ + thickness_) * (1 + 1e-9);
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Eigen::Vector3d d = x.col(i) - center_;
    const double dist = d.norm();
    if (dist > reach) continue;
    out.push_back({x.col(i), dist > 0 ? Eigen::Vector3d(d / dist) : Eigen::Vector3d::UnitY()});
  }
}

const EffectType& sphereEffectType() {
  static const EffectType type{
      "sphere",
      typeid(SphereParams),
      [] { return std::any(SphereParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& s = paramsOf<SphereParams>(a);
        f.point("center", s.center);
        f.length("radius", s.radius);
        f.nonNegative("thickness", s.thickness);
        f.nonNegative("friction", s.friction);
      },
      [](MechanicalSystem& s, const std::any& a) {
        const auto& p = paramsOf<SphereParams>(a);
        auto& sphere = s.addProjection(
            std::make_unique<SphereCollider>(p.center, p.radius, p.thickness, p.friction));
        if (!s.surface().empty()) sphere.keepOut(s.surface(), s.inverseMasses());
      },
  };
  return type;
}

}  // namespace a3
