#pragma once
// The data of the debug overlays (a3/geometry.h's OverlayData): what the physics knows and the
// picture does not, computed only when a front end asks for it, never during a step.

#include "a3/geometry.h"
#include "a3/particle_system.h"

namespace a3 {

/// Fills out.overlays with the data of the overlays `which` asks for (Overlay bits) at the
/// system's current state, and empties the others. A system that is not mechanical (the simple
/// system) has none of them.
void describeOverlays(const ParticleSystem& system, unsigned which, Geometry& out);

/// Per particle, the largest stretch |x_i - x_j| / r - 1 of the springs at it, flex springs
/// left out (they measure bending), and 0 where every spring is compressed or there is none.
void springStretch(const MechanicalSystem& system, ConstPoints x, Eigen::VectorXd& stretch);

/// Per particle, the rigid constraints' force f_i = Σ_k λ_k ∂C_k/∂x_i at state X: the λ
/// that evalF solves for there (constraints/rigid_constraints.h). No columns when the
/// system has no rigid constraints.
void constraintForces(const MechanicalSystem& system, const State& X, double t,
                      Eigen::Matrix3Xd& forces);

}  // namespace a3
