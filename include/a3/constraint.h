#pragma once
// A hard constraint that is not a force (a collider): a projection after each step.

#include <string_view>

#include "a3/geometry.h"
#include "a3/state.h"

namespace a3 {

class Constraint {
 public:
  virtual ~Constraint() = default;
  virtual std::string_view name() const = 0;
  /// Maps positions x and velocities v at time t back onto the allowed set.
  virtual void project(Points x, Points v, double t) const = 0;
  /// How far particle positions x violate the constraint (0 when satisfied).
  virtual double violation(ConstPoints x) const = 0;
  /// Adds what should be drawn for it (a sphere, a floor).
  virtual void describe(Geometry& /*out*/) const {}
};

}  // namespace a3
