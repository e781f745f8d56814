#pragma once
// a3: particle systems and mass-spring cloth, stepped by any of its time steppers.
//
// Stepping a scene:
//   a3::Simulation sim = a3::loadScene("scenes/cloth.json");  // or a3::builtInScene("cloth")
//   sim.advance(300);                                         // 300 steps of the scene's solver
//   a3::positions(sim.system().state());                      // 3 × n particle positions
//
// Extending a3 (each header says how): a force is an Effect (a3/effect.h), a collider or other
// after-step correction a Projection (a3/projection.h), a constraint C(x) = 0 held by the
// force Jᵀλ a BilateralConstraint (a3/bilateral_constraint.h), a stepper a TimeStepper
// (a3/time_stepper.h), a kind of system a SystemType (a3/system_type.h).

#include <string>
#include <string_view>
#include <vector>

#include "a3/mechanical_system.h"
#include "a3/parallel.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"

namespace a3 {

/// The built-in scenes' names, in the window's `t` order ("simple", "pendulum", "chain",
/// "cloth", …).
std::vector<std::string_view> builtInScenes();

/// A built-in scene with the solver and step size it was made for. Throws
/// std::invalid_argument for a name that is none of builtInScenes().
Simulation builtInScene(std::string_view name);

/// A JSON scene file (see scenes/) with the solver and step size it names. Throws
/// std::runtime_error whose what() names the file, the field and what is accepted, when the
/// file cannot be read or is not a valid scene, and std::invalid_argument when its parameters
/// cannot make a system.
Simulation loadScene(const std::string& path);

}  // namespace a3
