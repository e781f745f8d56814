#pragma once
// The entries a scene file's "effects" list can hold beyond the system's own effects: each says
// how a scene file spells it and what it adds to a built system. They are registered as what
// they are: forces (wind) in forces/force_registry.cpp, after-step projections (the sphere, the
// floor, self-collision) in projections/projection_registry.cpp. Adding one is one file (whose
// .cpp defines its EffectType) and one line in its kind's registry; the scene parser, the
// printer and the builder follow the registries.

#include <any>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "a3/scene_fields.h"

namespace a3 {

class MechanicalSystem;

struct EffectType {
  std::string_view name;         ///< the "type" of an entry of a scene file's "effects"
  const std::type_info& params;  ///< the C++ type of its parameters (WindParams)
  std::any (*defaults)();
  /// Reads or writes the entry's fields (the "type" aside).
  void (*fields)(SceneFields& f, std::any& params);
  /// Adds the effect (a force, a collider) to a built system.
  void (*apply)(MechanicalSystem& system, const std::any& params);
};

/// The registered forces, and the registered projections (colliders).
const std::vector<const EffectType*>& forceTypes();
const std::vector<const EffectType*>& projectionTypes();
/// Both, forces first: every entry a scene's "effects" can name, in the order of help texts.
const std::vector<const EffectType*>& effectTypes();
const EffectType* findEffectType(std::string_view name);
/// The type whose parameters are of C++ type `params`; throws std::logic_error if none is.
const EffectType& effectTypeOf(const std::type_info& params);

/// One effect of a scene: its type and parameters.
struct EffectSpec {
  const EffectType* type;
  std::any params;

  template <class P>
  static EffectSpec of(P params) {
    return {&effectTypeOf(typeid(P)), std::move(params)};
  }
  template <class P>
  const P* get_if() const {
    return std::any_cast<P>(&params);
  }
};

}  // namespace a3
