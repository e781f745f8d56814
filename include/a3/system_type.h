#pragma once
// The kinds of system a scene can hold ("simple", "pendulum", "chain", "cloth", "jelly", …):
// each says how its parameters are spelt in scene files and how it is built. Adding one is
// one file (the system, whose .cpp defines its SystemType) and one line in system_types.cpp;
// the scene parser, the printer and their messages follow the registry.

#include <any>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "a3/particle_system.h"
#include "a3/scene_fields.h"

namespace a3 {

/// An effect a system builds itself from its own parameters (gravity, drag, its springs), as
/// a scene file's "effects" list names it: the file lists it when it is on, and an effect the
/// list does not name is off.
struct SystemEffect {
  std::string_view name;
  bool on;                                   ///< on in the parameters it was made from
  std::function<void()> off;                 ///< turns it off in them
  std::function<void(SceneFields&)> fields;  ///< reading: turns it on (its defaults, then the
                                             ///< file's fields); writing: prints them
};

struct SystemType {
  std::string_view name;         ///< the "type" of a scene file's "system"
  std::string_view description;  ///< for help texts
  const std::type_info& params;  ///< the C++ type of its parameters (ClothParams)
  std::any (*defaults)();        ///< the parameters of a scene file that gives none
  /// Reads or writes the fields of the "system" object (the "type" aside).
  void (*fields)(SceneFields& f, std::any& params);
  /// Its own effects over `params` (the functions refer into them); none for a system that is
  /// not mechanical, which then takes no effect at all.
  std::vector<SystemEffect> (*effects)(std::any& params);
  std::unique_ptr<ParticleSystem> (*build)(const std::any& params);
  long (*particles)(const std::any& params);  ///< how many particles it would make
  bool mechanical;  ///< builds a MechanicalSystem (masses and forces; takes effects)
  bool rigid;       ///< builds rigid constraints of its own (a scene's drift control applies)
};

/// Every registered system type, in the order of help texts.
const std::vector<const SystemType*>& systemTypes();
/// The type of this name, or nullptr.
const SystemType* findSystemType(std::string_view name);
/// The type whose parameters are of C++ type `params`; throws std::logic_error if none is.
const SystemType& systemTypeOf(const std::type_info& params);
/// "simple, pendulum, chain, cloth or jelly": for messages.
std::string systemTypeNames();

/// A system type's parameters (a ClothParams, a ChainParams, …) with their type.
class SystemParams {
 public:
  SystemParams();  ///< the simple system's defaults
  template <class P, class = std::enable_if_t<!std::is_same_v<std::decay_t<P>, SystemParams>>>
  SystemParams(P params)  // NOLINT: implicit, as for a variant (spec.system = ClothParams{})
      : type_(&systemTypeOf(typeid(P))), value_(std::move(params)) {}
  SystemParams(const SystemType& type, std::any params);

  const SystemType& type() const { return *type_; }
  /// The type's name in scene files ("cloth").
  std::string_view typeName() const { return type_->name; }
  /// The parameters if they are a P, else nullptr.
  template <class P>
  P* get_if() {
    return std::any_cast<P>(&value_);
  }
  template <class P>
  const P* get_if() const {
    return std::any_cast<P>(&value_);
  }
  std::any& value() { return value_; }
  const std::any& value() const { return value_; }

 private:
  const SystemType* type_;
  std::any value_;
};

/// The own effects most mechanical systems share: gravity of strength g along -y (listed
/// without "g": 9.8) and viscous drag F = -k v (listed without "k": `k`'s default).
SystemEffect gravityEffect(double& g);
SystemEffect dragEffect(double& k, double defaultK);

}  // namespace a3
