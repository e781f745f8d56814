#pragma once
// One physical effect (gravity, drag, springs, wind, …): a scene creates only those it names.

#include <string_view>

#include "a3/state.h"

namespace a3 {

class ForceJacobian;

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string_view name() const = 0;

  /// Adds this effect's force on every particle to f (3×n, one column per particle).
  virtual void addForces(ConstPoints x, ConstPoints v, double t, Points f) const = 0;

  /// Potential energy whose negative gradient is the (conservative part of the) force.
  virtual double potentialEnergy(ConstPoints /*x*/, double /*t*/) const { return 0.0; }

  /// Adds ∂F/∂x and ∂F/∂v of this effect's force at (x, v, t) to J (see ForceJacobian for its
  /// recording and filling phases). The default adds nothing: implicit steppers then treat the
  /// effect explicitly (its force still enters their right-hand side). Gravity needs none.
  virtual void addJacobians(ConstPoints /*x*/, ConstPoints /*v*/, double /*t*/,
                            ForceJacobian& /*J*/) const {}
};

}  // namespace a3
