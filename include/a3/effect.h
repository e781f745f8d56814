#pragma once
// One physical effect (gravity, drag, springs, wind, …): a scene creates only those it names.

#include <string_view>

#include "a3/state.h"

namespace a3 {

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string_view name() const = 0;

  /// Adds this effect's force on every particle to f (3×n, one column per particle).
  virtual void addForces(ConstPoints x, ConstPoints v, double t, Points f) const = 0;

  /// Potential energy whose negative gradient is the (conservative part of the) force.
  virtual double potentialEnergy(ConstPoints /*x*/, double /*t*/) const { return 0.0; }
};

}  // namespace a3
