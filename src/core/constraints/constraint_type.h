#pragma once
// The rigid constraints a scene adds to a mechanical system beyond those the system builds
// itself (a rod, a circular wire, a plane, a line): each says how a scene file's
// "constraints" list spells it and what it adds. Adding one is its constraint's file (whose
// .cpp defines its ConstraintType) and one line in constraint_types.cpp; the scene parser,
// the printer and the builder follow the registry. A system with none pays nothing for them
// (constraints/rigid_constraints.h).

#include <any>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "a3/scene_fields.h"

namespace a3 {

class MechanicalSystem;

struct ConstraintType {
  std::string_view name;         ///< the "type" of an entry of a scene file's "constraints"
  std::string_view description;  ///< for help texts
  const std::type_info& params;  ///< the C++ type of its parameters (RodParams)
  std::any (*defaults)();
  /// Reads or writes the entry's fields (the "type" aside); particle indices are checked
  /// against the `particles` of the scene's system.
  void (*fields)(SceneFields& f, std::any& params, long particles);
  /// Adds the constraint to a built system (MechanicalSystem::addRigidConstraint).
  void (*apply)(MechanicalSystem& system, const std::any& params);
};

/// Every registered constraint type, in the order of help texts.
const std::vector<const ConstraintType*>& constraintTypes();
const ConstraintType* findConstraintType(std::string_view name);
/// The type whose parameters are of C++ type `params`; throws std::logic_error if none is.
const ConstraintType& constraintTypeOf(const std::type_info& params);
/// "rod, circle, plane or line": for messages.
std::string constraintTypeNames();

/// One constraint of a scene: its type and parameters.
struct ConstraintSpec {
  const ConstraintType* type;
  std::any params;

  template <class P>
  static ConstraintSpec of(P params) {
    return {&constraintTypeOf(typeid(P)), std::move(params)};
  }
  template <class P>
  const P* get_if() const {
    return std::any_cast<P>(&params);
  }
};

}  // namespace a3
