#pragma once
// A scene as data: which system with which parameters, which effects and constraints,
// camera, solver.
// Parsed from and printed to JSON (scene_json.h); built into a simulation (scene_builder.h).

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "a3/preconditioner.h"
#include "a3/swing.h"
#include "a3/system_type.h"
#include "constraints/constraint_type.h"
#include "constraints/drift_control.h"
#include "scene/camera.h"
#include "scene/effect_type.h"

namespace a3 {

struct SceneSpec {
  std::string name;
  std::string description;
  /// The system and its own effects: gravity, drag and spring constants live in each
  /// system's parameters (a zero means the effect is absent); a scene file lists them under
  /// "effects" (system_type.h).
  SystemParams system;
  /// The effects added to the system beyond its own (wind, colliders), in the order listed.
  std::vector<EffectSpec> effects;
  /// The rigid constraints added to the system beyond its own (rods, wires), in the order
  /// listed.
  std::vector<ConstraintSpec> constraints;
  /// Applied to every rigid constraint of the built system, its own and the listed ones
  /// (nothing happens in a system without any).
  DriftControl drift{0.0, 0.0, true};
  /// The pins' swing: its motion (the `s` key's) and, when a run should swing by itself, its
  /// start and stop (a3/swing.h).
  SwingParams swing;
  CameraSpec camera;
  char solver = 'r';
  double stepSize = 0.01;
  /// Implicit Euler's preconditioner on this scene (whichever solver the scene names; a scene
  /// file's "preconditioner", written only when not block Jacobi).
  Preconditioner preconditioner = Preconditioner::kBlockJacobi;
  /// The largest step at which each explicit solver keeps the scene stable at its default size,
  /// as measured (make stability); solvers not listed are not known to fail. The window leaves a
  /// solver that would explode here for the scene's own, and divergence messages quote it.
  std::map<char, double> stableSteps;

  /// Whether the built system holds rigid constraints, its own or listed ones.
  bool hasRigidConstraints() const { return system.type().rigid || !constraints.empty(); }

  /// The parameters of the scene's first effect of parameter type P (WindParams), or nullptr.
  template <class P>
  const P* find() const {
    for (const EffectSpec& e : effects)
      if (const P* p = e.get_if<P>()) return p;
    return nullptr;
  }
  /// Removes every effect of parameter type P (SelfCollisionParams); returns how many.
  template <class P>
  std::size_t remove() {
    const std::size_t before = effects.size();
    effects.erase(std::remove_if(effects.begin(), effects.end(),
                                 [](const EffectSpec& e) { return e.get_if<P>() != nullptr; }),
                  effects.end());
    return before - effects.size();
  }
  /// Adds an effect by its parameters (its type is the one registered for P).
  template <class P>
  void add(P params) {
    effects.push_back(EffectSpec::of(std::move(params)));
  }
  /// Adds a rigid constraint by its parameters (RodParams).
  template <class P>
  void addConstraint(P params) {
    constraints.push_back(ConstraintSpec::of(std::move(params)));
  }
};

}  // namespace a3
