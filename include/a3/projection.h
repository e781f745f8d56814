#pragma once
// A hard constraint that is not a force (a collider): a projection after each step.

#include <string_view>
#include <vector>

#include "a3/distance_row.h"
#include "a3/geometry.h"
#include "a3/state.h"

namespace a3 {

class Projection {
 public:
  virtual ~Projection() = default;
  virtual std::string_view name() const = 0;
  /// Maps positions x and velocities v at time t back onto the allowed set; h is the step just
  /// taken (0 when the projection follows no step, as at the start), for constraints whose
  /// velocity correction follows from their position correction (v += Δx / h). start holds
  /// the positions the step began from, or no columns when they are not known.
  virtual void project(Points x, Points v, ConstPoints start, double t, double h) const = 0;
  /// How far particle positions x violate the constraint (0 when satisfied).
  virtual double violation(ConstPoints x) const = 0;
  /// A position-based stepper's form of this projection (a3/distance_row.h): appends rows
  /// that hold what it holds and returns true, or returns false (the default) and appends
  /// nothing. The projection still runs after every step, for every stepper.
  virtual bool distanceRows(std::vector<DistanceRow>& /*out*/) const { return false; }
  /// Adds what should be drawn for it (a sphere, a floor).
  virtual void describe(Geometry& /*out*/) const {}
  /// Adds the contacts it holds at positions x (a particle on or within its surface, with the
  /// surface's outward normal); colliders only, for the debug overlay.
  virtual void describeContacts(ConstPoints /*x*/, std::vector<Contact>& /*out*/) const {}
};

}  // namespace a3
