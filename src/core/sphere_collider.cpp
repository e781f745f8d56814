#include "a3/sphere_collider.h"

#include <algorithm>
#include <cmath>

#include "a3/coulomb_friction.h"
#include "a3/effect_type.h"
#include "a3/mechanical_system.h"

namespace a3 {

SphereCollider::SphereCollider(const Eigen::Vector3d& center, double radius, double thickness,
                               double friction)
    : center_(center), radius_(radius), thickness_(thickness), friction_(friction) {}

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
}

double SphereCollider::violation(ConstPoints x) const {
  const double reach = radius_ + thickness_;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    worst = std::max(worst, reach - (x.col(i) - center_).norm());
  return worst;
}

void SphereCollider::describe(Geometry& out) const { out.spheres.push_back({center_, radius_}); }

const EffectType& sphereEffectType() {
  static const EffectType type{
      "sphere",
      typeid(SphereParams),
      [] { return std::any(SphereParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& s = paramsOf<SphereParams>(a);
        f.vec3("center", s.center);
        f.positive("radius", s.radius);
        f.nonNegative("thickness", s.thickness);
        f.nonNegative("friction", s.friction);
      },
      [](MechanicalSystem& s, const std::any& a) {
        const auto& p = paramsOf<SphereParams>(a);
        s.addConstraint(
            std::make_unique<SphereCollider>(p.center, p.radius, p.thickness, p.friction));
      },
  };
  return type;
}

}  // namespace a3
