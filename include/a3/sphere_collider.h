#pragma once

#include "a3/constraint.h"

namespace a3 {

struct EffectType;

struct SphereParams {
  Eigen::Vector3d center = Eigen::Vector3d(0, 0, 0);
  double radius = 0.5;
  double thickness = 0.03;  ///< particles stop this far outside the surface
  double friction = 0.0;    ///< Coulomb's coefficient μ (0: frictionless)
};

/// A solid sphere. After each step a particle inside the collision radius (radius + thickness)
/// is moved radially to its surface, x ← c + (r + δ) (x - c)/|x - c|, and its inward normal
/// velocity is removed, v ← v - min(v·n, 0) n; with friction μ > 0, Coulomb friction then
/// slows its tangential velocity (a3/coulomb_friction.h), and one that friction stops goes
/// back to where it began the step, projected onto the surface.
class SphereCollider final : public Constraint {
 public:
  SphereCollider(const Eigen::Vector3d& center, double radius, double thickness,
                 double friction = 0.0);
  std::string_view name() const override { return "sphere"; }
  void project(Points x, Points v, ConstPoints start, double t, double h) const override;
  double violation(ConstPoints x) const override;
  void describe(Geometry& out) const override;

  const Eigen::Vector3d& center() const { return center_; }
  /// Moves the sphere (the arrow keys); particles are pushed out at the next projection.
  void setCenter(const Eigen::Vector3d& c) { center_ = c; }
  double radius() const { return radius_; }
  double thickness() const { return thickness_; }
  double friction() const { return friction_; }

 private:
  Eigen::Vector3d center_;
  double radius_;
  double thickness_;
  double friction_;
};

/// The sphere as scene files spell it ({"type": "sphere", "radius": 0.5, …}).
const EffectType& sphereEffectType();

}  // namespace a3
