#pragma once
// One physical effect (gravity, drag, springs, wind, …): a scene creates only those it names.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "a3/distance_row.h"
#include "a3/state.h"

namespace a3 {

class ForceJacobian;

/// Every const member may run on several threads at once: MechanicalSystem splits one
/// evaluation over threads, and several evaluations of one system may run at once (evalF is
/// pure). So an effect keeps no state of an evaluation in itself: scratch memory it needs is
/// the calling thread's own (Springs), and a cache it fills lazily is guarded (Springs' plan).
class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string_view name() const = 0;

  /// Adds this effect's force on every particle to f (3×n, one column per particle).
  virtual void addForces(ConstPoints x, ConstPoints v, double t, Points f) const = 0;

  // --- optional: evaluation by particle range (MechanicalSystem splits the particles over
  // threads): addRangeForces on ranges covering [0, n), at the same time on different threads.
  // The forces on a particle must not depend on how [0, n) is cut into ranges, and must be
  // those addForces adds (bit for bit).

  /// True if the effect implements the range form below.
  virtual bool splitsByParticle() const { return false; }
  /// Adds this effect's force on particles [begin, end) to their columns of f (and writes no
  /// other column). Called only when splitsByParticle().
  virtual void addRangeForces(ConstPoints /*x*/, ConstPoints /*v*/, double /*t*/, Points /*f*/,
                              int /*begin*/, int /*end*/) const {}

  /// True if the effect's Jacobians also have the range form below (an effect that splits by
  /// particle and adds no Jacobians, like gravity, says true and leaves it empty).
  virtual bool splitsJacobiansByParticle() const { return false; }
  /// Adds the parts of this effect's ∂F/∂x and ∂F/∂v that belong to rows [begin, end) of J's
  /// combined form (ForceJacobian::addPairInRows says which) and writes no other: on ranges
  /// covering [0, n), at the same time on different threads. Each block must get what
  /// addJacobians adds to it, in the same order. Called only when splitsJacobiansByParticle()
  /// and J is filled in the combined form.
  virtual void addRangeJacobians(ConstPoints /*x*/, ConstPoints /*v*/, double /*t*/,
                                 ForceJacobian& /*J*/, int /*begin*/, int /*end*/) const {}
  /// Why positions x are a state no sane run reaches (a spring torn to many times its rest
  /// length), or nothing; checked after every step, so it must be cheap and must not
  /// allocate unless it finds something.
  virtual std::optional<std::string> findDivergence(ConstPoints /*x*/) const {
    return std::nullopt;
  }

  /// Potential energy whose negative gradient is the (conservative part of the) force.
  virtual double potentialEnergy(ConstPoints /*x*/, double /*t*/) const { return 0.0; }
  /// The most power the force can put into the particles at positions x and time t, whatever
  /// their velocities, beyond what potentialEnergy accounts for: 0 for a conservative or a
  /// dissipative force; a force that feeds the system (wind) says how much at most. The energy
  /// check (system/energy_check.h) takes it as a source.
  virtual double powerBound(ConstPoints /*x*/, double /*t*/) const { return 0.0; }

  /// Adds ∂F/∂x and ∂F/∂v of this effect's force at (x, v, t) to J (see ForceJacobian for its
  /// recording and filling phases). The default adds nothing: implicit steppers then treat the
  /// effect explicitly (its force still enters their right-hand side). Gravity needs none.
  virtual void addJacobians(ConstPoints /*x*/, ConstPoints /*v*/, double /*t*/,
                            ForceJacobian& /*J*/) const {}

  /// A position-based stepper's form of this effect (a3/distance_row.h): appends rows whose
  /// projection is the whole of its force and returns true, or returns false (the default)
  /// and appends nothing: the stepper then adds its force. Called when a stepper builds its
  /// rows, not in a step.
  virtual bool distanceRows(std::vector<DistanceRow>& /*out*/) const { return false; }

  /// addForces and addJacobians in one pass, for an effect whose two share work (a hinge's
  /// angle, a triangle's frame): the same forces, bit for bit, and the same Jacobians. Called
  /// for the effects that do not split by particle (MechanicalSystem::forcesAndJacobians).
  virtual void addForcesAndJacobians(ConstPoints x, ConstPoints v, double t, Points f,
                                     ForceJacobian& J) const {
    addForces(x, v, t, f);
    addJacobians(x, v, t, J);
  }
};

}  // namespace a3
