#pragma once
// How far a system's rigid constraints may drift: Witkin's feedback terms and the projection
// after each step.

#include "a3/mechanical_system.h"

namespace a3 {

struct DriftControl {
  double stiffness = 0.0;  ///< k_s (1/s²) of C̈ = -k_s C - k_d Ċ
  double damping = 0.0;    ///< k_d (1/s)
  bool project = false;    ///< a RigidProjection (constraints/rigid_projection.h) after each step
};

/// Sets the feedback terms of the system's rigid constraints and, with `project`, adds a
/// RigidProjection among its constraints unless it has one (or the system has no rigid
/// constraint). Throws std::invalid_argument on a
/// negative or non-finite k_s or k_d.
void controlDrift(MechanicalSystem& system, const DriftControl& drift);

}  // namespace a3
