#pragma once

#include <vector>

#include "a3/projection.h"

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
/// back to where it began the step, projected onto the surface. With a surface (keepOut), the
/// surface's triangles are then pushed out of r + δ/2 (sphere_collider.cpp), so that no point
/// of the drawn surface is inside the sphere.
class SphereCollider final : public Projection {
 public:
  SphereCollider(const Eigen::Vector3d& center, double radius, double thickness,
                 double friction = 0.0);
  std::string_view name() const override { return "sphere"; }
  void project(Points x, Points v, ConstPoints start, double t, double h) const override;
  double violation(ConstPoints x) const override;
  void describe(Geometry& out) const override;
  /// Every particle within (r + δ)(1 + 1e-9) of the centre, at its position, with the normal
  /// (x - c)/|x - c|.
  void describeContacts(ConstPoints x, std::vector<Contact>& out) const override;

  /// Keeps the triangles (over the particles, of inverse masses w) out of the sphere too; no
  /// triangles: only the particles are kept out.
  void keepOut(std::vector<Eigen::Vector3i> triangles, Eigen::VectorXd inverseMasses);
  const std::vector<Eigen::Vector3i>& keptOut() const { return triangles_; }
  /// The distance r + δ/2 from the centre that the triangles are kept beyond.
  double surfaceClearance() const { return radius_ + 0.5 * thickness_; }

  const Eigen::Vector3d& center() const { return center_; }
  /// Moves the sphere (the arrow keys); particles are pushed out at the next projection.
  void setCenter(const Eigen::Vector3d& c) { center_ = c; }
  double radius() const { return radius_; }
  double thickness() const { return thickness_; }
  double friction() const { return friction_; }

 private:
  /// The triangles' pass (sphere_collider.cpp).
  void pushTrianglesOut(Points x, Points v) const;

  Eigen::Vector3d center_;
  double radius_;
  double thickness_;
  double friction_;
  std::vector<Eigen::Vector3i> triangles_;
  Eigen::VectorXd inverseMass_;
};

/// The sphere as scene files spell it ({"type": "sphere", "radius": 0.5, "friction": 0.5, …}).
const EffectType& sphereEffectType();

}  // namespace a3
