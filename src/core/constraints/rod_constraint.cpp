#include "constraints/rod_constraint.h"

#include <any>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "a3/mechanical_system.h"
#include "constraints/constraint_type.h"

namespace a3 {

namespace {
void checkLength(double length) {
  if (!(length > 0.0) || !std::isfinite(length))
    throw std::invalid_argument("a rod's length must be positive and finite");
}
}  // namespace

RodConstraint::RodConstraint(int i, int j, double length)
    : i_(i), j_(j), fixed_(false), point_(Eigen::Vector3d::Zero()), length_(length) {
  if (i < 0 || j < 0) throw std::invalid_argument("a rod's particle index is negative");
  if (i == j) throw std::invalid_argument("a rod joins two different particles");
  checkLength(length);
}

RodConstraint::RodConstraint(int i, const Eigen::Vector3d& point, double length)
    : i_(i), j_(i), fixed_(true), point_(point), length_(length) {
  if (i < 0) throw std::invalid_argument("a rod's particle index is negative");
  if (!point.allFinite()) throw std::invalid_argument("a rod's fixed point must be finite");
  checkLength(length);
}

void RodConstraint::evaluate(ConstPoints x, ConstPoints v, ConstraintRow* out) const {
  ConstraintRow& r = *out;
  r.i = i_;
  r.j = j_;
  const double L = length_;
  if (fixed_) {
    // d = x_i - p: C = (d·d - L²)/(2L), ∂C/∂x_i = d/L, J̇ q̇ = v_i·v_i / L
    const Eigen::Vector3d d = x.col(i_) - point_;
    r.c = (d.squaredNorm() - L * L) / (2 * L);
    r.gi = d / L;
    r.gj.setZero();
    r.jdotv = v.col(i_).squaredNorm() / L;
    return;
  }
  // d = x_i - x_j: C = (d·d - L²)/(2L), ∂C/∂x_i = d/L = -∂C/∂x_j, J̇ q̇ = |v_i - v_j|² / L
  const Eigen::Vector3d d = x.col(i_) - x.col(j_);
  r.c = (d.squaredNorm() - L * L) / (2 * L);
  r.gi = d / L;
  r.gj = -r.gi;
  r.jdotv = (v.col(i_) - v.col(j_)).squaredNorm() / L;
}

std::string RodConstraint::describe() const {
  char buf[160];
  if (fixed_)
    std::snprintf(buf, sizeof buf, "rod from particle %d to the point (%g, %g, %g), length %g", i_,
                  point_.x(), point_.y(), point_.z(), length_);
  else
    std::snprintf(buf, sizeof buf, "rod between particles %d and %d, length %g", i_, j_, length_);
  return buf;
}

void RodConstraint::draw(ConstPoints x, Geometry& out) const {
  if (!fixed_) {
    out.segments.push_back({i_, j_, SpringKind::kOther});
    return;
  }
  out.guides.push_back(x.col(i_));
  out.guides.push_back(point_);
  out.anchors.push_back(point_);
}

const ConstraintType& rodConstraintType() {
  static const ConstraintType type{
      "rod",
      "a rigid rod from a particle to another (\"other\") or to a fixed \"point\"",
      typeid(RodParams),
      [] { return std::any(RodParams{}); },
      [](SceneFields& f, std::any& a, long particles) {
        auto& p = paramsOf<RodParams>(a);
        const long long last = particles - 1;
        f.integer("particle", p.particle, 0, static_cast<int>(last));
        const bool toParticle = f.reading() ? f.has("other") : p.other >= 0;
        if (toParticle) {
          f.integer("other", p.other, 0, static_cast<int>(last));
          if (f.reading() && p.other == p.particle)
            f.fail("other", "a particle other than \"particle\"");
          if (f.reading() && f.has("point"))
            f.fail("point", "no point: the rod joins two particles");
        } else {
          if (f.reading() && !f.has("point"))
            f.fail("point", "the rod's fixed end [x, y, z] (or \"other\", a particle)");
          f.point("point", p.point);
        }
        // 0 (not written): the distance at the start.
        if (f.reading() ? f.has("length") : p.length > 0) f.length("length", p.length);
      },
      [](MechanicalSystem& s, const std::any& a) {
        const auto& p = paramsOf<RodParams>(a);
        const Eigen::Vector3d end = p.other >= 0 ? s.initialPosition(p.other) : p.point;
        double length = p.length;
        if (length == 0) length = (s.initialPosition(p.particle) - end).norm();
        if (length == 0)
          throw std::invalid_argument(
              "particle " + std::to_string(p.particle) +
              " starts where the rod's other end is, so its length is 0; give a \"length\"");
        if (p.other >= 0)
          s.addRigidConstraint(std::make_unique<RodConstraint>(p.particle, p.other, length));
        else
          s.addRigidConstraint(std::make_unique<RodConstraint>(p.particle, p.point, length));
      },
  };
  return type;
}

}  // namespace a3
