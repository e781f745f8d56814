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

  // --- optional: evaluation by particle range (MechanicalSystem splits the particles over
  // threads). An evaluation of n particles calls prepareRanges(n) once, then gatherRange on
  // ranges covering [0, n), then, once every gatherRange has returned, addRangeForces on the
  // same ranges; calls on different ranges may run at the same time on different threads.
  // The forces on a particle must not depend on how [0, n) is cut into ranges, and must be
  // those addForces adds (bit for bit).

  /// True if the effect implements the range form below.
  virtual bool splitsByParticle() const { return false; }
  /// Before an evaluation by ranges of n particles (one thread): sizes scratch, builds plans.
  virtual void prepareRanges(int /*particles*/) const {}
  /// Copies what other ranges' forces read of particles [begin, end) (e.g. positions into
  /// scratch). The default copies nothing.
  virtual void gatherRange(ConstPoints /*x*/, ConstPoints /*v*/, double /*t*/, int /*begin*/,
                           int /*end*/) const {}
  /// Adds this effect's force on particles [begin, end) to their columns of f (and writes no
  /// other column). Called only when splitsByParticle().
  virtual void addRangeForces(ConstPoints /*x*/, ConstPoints /*v*/, double /*t*/, Points /*f*/,
                              int /*begin*/, int /*end*/) const {}

  /// Potential energy whose negative gradient is the (conservative part of the) force.
  virtual double potentialEnergy(ConstPoints /*x*/, double /*t*/) const { return 0.0; }

  /// Adds ∂F/∂x and ∂F/∂v of this effect's force at (x, v, t) to J (see ForceJacobian for its
  /// recording and filling phases). The default adds nothing: implicit steppers then treat the
  /// effect explicitly (its force still enters their right-hand side). Gravity needs none.
  virtual void addJacobians(ConstPoints /*x*/, ConstPoints /*v*/, double /*t*/,
                            ForceJacobian& /*J*/) const {}
};

}  // namespace a3
