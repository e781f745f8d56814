#pragma once

#include "a3/projection.h"

namespace a3 {

struct EffectType;

struct FloorParams {
  double height = -1.5;
  double friction = 0.0;  ///< Coulomb's coefficient μ (0: frictionless)
};

/// The floor, the plane y = height. After each step a particle on or below it is put on it
/// (y ← height) and its downward velocity removed (v_y ← max(v_y, 0)); with friction μ > 0,
/// Coulomb friction then slows its horizontal velocity (a3/coulomb_friction.h), and one that
/// friction stops goes back to the horizontal position it began the step from.
class FloorCollider final : public Projection {
 public:
  explicit FloorCollider(double height, double friction = 0.0)
      : height_(height), friction_(friction) {}
  std::string_view name() const override { return "floor"; }
  void project(Points x, Points v, ConstPoints start, double t, double h) const override;
  double violation(ConstPoints x) const override;
  void describe(Geometry& out) const override { out.floorHeight = height_; }
  /// Every particle with y <= height + kContactSlack, at its position, normal +y.
  void describeContacts(ConstPoints x, std::vector<Contact>& out) const override;
  /// How far above the floor a particle still counts as touching it (m): the projection puts
  /// one that went below exactly on it, so this only absorbs round-off.
  static constexpr double kContactSlack = 1e-9;
  double height() const { return height_; }
  double friction() const { return friction_; }

 private:
  double height_;
  double friction_;
};

/// The floor as scene files spell it ({"type": "floor", "height": -1.5, "friction": 0.5}).
const EffectType& floorEffectType();

}  // namespace a3
