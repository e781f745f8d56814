#pragma once
// A distance constraint between two particles, as a position-based stepper projects it.

namespace a3 {

/// C = |x_i - x_j| - rest, held with compliance α: an elastic row (α = 1/k) is the spring of
/// stiffness k, a rigid one (α = 0) a rod; a unilateral row acts only while C > 0 (a strain
/// limit, a tether). damping is a damper of coefficient c (N s/m) along the row, as a spring's.
/// Effects and projections that can be written as such rows give them (Effect::distanceRows,
/// Projection::distanceRows); a position-based stepper projects them in its substeps instead
/// of adding the effect's force (a projection still runs after each step, as for any stepper).
struct DistanceRow {
  int i = 0, j = 0;
  double rest = 0.0;
  double compliance = 0.0;  ///< α, in m/N
  double damping = 0.0;     ///< c, in N s/m
  bool unilateral = false;
};

}  // namespace a3
