#pragma once

#include "a3/constraint.h"

namespace a3 {

struct EffectType;

struct FloorParams {
  double height = -1.5;
};

/// A frictionless floor, the plane y = height. After each step a particle below it is put on
/// it (y ← height) and its downward velocity removed (v_y ← max(v_y, 0)).
class FloorCollider final : public Constraint {
 public:
  explicit FloorCollider(double height) : height_(height) {}
  std::string_view name() const override { return "floor"; }
  void project(Points x, Points v, ConstPoints start, double t, double h) const override;
  double violation(ConstPoints x) const override;
  void describe(Geometry& out) const override { out.floorHeight = height_; }
  double height() const { return height_; }

 private:
  double height_;
};

/// The floor as scene files spell it ({"type": "floor", "height": -1.5}).
const EffectType& floorEffectType();

}  // namespace a3
