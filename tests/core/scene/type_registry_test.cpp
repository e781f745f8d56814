// The system and effect registries drive the scene parser, the printer and their messages:
// every registered type reads, prints and builds through its one description.

#include <gtest/gtest.h>

#include <algorithm>

#include "a3/mechanical_system.h"
#include "a3/system_type.h"
#include "forces/wind.h"
#include "scene/effect_type.h"
#include "scene/scene_builder.h"
#include "scene/scene_json.h"
#include "scene_error.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

std::string errorOf(const std::string& text) { return test::sceneErrorOf(text); }

TEST(SystemRegistry, EveryTypeIsFoundByNameAndByItsParameters) {
  ASSERT_GE(systemTypes().size(), 5u);
  for (const SystemType* t : systemTypes()) {
    EXPECT_EQ(findSystemType(t->name), t);
    EXPECT_EQ(&systemTypeOf(t->params), t);
    EXPECT_EQ(t->defaults().type(), t->params) << t->name;
    EXPECT_NE(systemTypeNames().find(t->name), std::string::npos);
  }
  EXPECT_EQ(findSystemType("rope"), nullptr);
  EXPECT_THROW(systemTypeOf(typeid(int)), std::logic_error);
  EXPECT_THROW(SystemParams(*findSystemType("cloth"), std::any(3)), std::logic_error);
}

TEST(SystemRegistry, ATypeGivenOnlyByNameGetsItsDefaultsPrintsAndReadsBack) {
  for (const SystemType* t : systemTypes()) {
    const std::string name(t->name);
    const SceneSpec spec = parseScene(R"({"system": {"type": ")" + name + R"("}})", "t.json");
    EXPECT_EQ(&spec.system.type(), t);
    const std::string printed = sceneToJson(spec);
    EXPECT_EQ(sceneToJson(parseScene(printed, "p.json")), printed) << name;
    Scene scene = buildScene(spec);
    EXPECT_EQ(scene.system->particleCount(), t->particles(spec.system.value())) << name;
    EXPECT_EQ(dynamic_cast<MechanicalSystem*>(scene.system.get()) != nullptr, t->mechanical);
  }
}

TEST(SystemRegistry, UnknownTypeAndFieldMessagesListWhatTheRegistryHolds) {
  const std::string unknown = errorOf(R"({"system": {"type": "rope"}})");
  for (const SystemType* t : systemTypes())
    EXPECT_NE(unknown.find(t->name), std::string::npos) << unknown;
  // The fields a type asks for are the ones its message lists, in its order.
  EXPECT_NE(errorOf(R"({"system": {"type": "jelly", "d": 3}})")
                .find("expected one of type, a, b, c, spacing, mass, origin"),
            std::string::npos);
}

TEST(SystemRegistry, OwnEffectsNotListedAreOffAndListedOnesTakeTheirDefaults) {
  const SceneSpec spec = parseScene(
      R"({"system": {"type": "cloth"}, "effects": [{"type": "gravity"}, {"type": "springs"}]})",
      "t.json");
  const ClothParams& p = *spec.system.get_if<ClothParams>();
  const ClothParams d;
  EXPECT_EQ(p.gravity, 9.8);
  EXPECT_EQ(p.drag, 0.0);
  EXPECT_FALSE(p.strainLimit.has_value());
  EXPECT_EQ(p.kStructural, d.kStructural);
  EXPECT_EQ(p.kShear, d.kShear);
  EXPECT_EQ(p.damping, d.damping);
  EXPECT_TRUE(spec.effects.empty());
}

TEST(EffectRegistry, EveryEffectTypeReadsPrintsAndIsAddedToTheSystem) {
  ASSERT_GE(effectTypes().size(), 3u);
  for (const EffectType* t : effectTypes()) {
    EXPECT_EQ(findEffectType(t->name), t);
    EXPECT_EQ(&effectTypeOf(t->params), t);
    const std::string name(t->name);
    const SceneSpec spec = parseScene(
        R"({"system": {"type": "cloth", "n": 4}, "effects": [{"type": ")" + name + R"("}]})",
        "t.json");
    ASSERT_EQ(spec.effects.size(), 1u);
    EXPECT_EQ(spec.effects[0].type, t);
    const std::string printed = sceneToJson(spec);
    EXPECT_EQ(sceneToJson(parseScene(printed, "p.json")), printed) << name;
    // The built system has exactly one more effect or collider than the cloth alone.
    Scene with = buildScene(spec);
    SceneSpec bare = spec;
    bare.effects.clear();
    Scene without = buildScene(bare);
    auto& a = dynamic_cast<MechanicalSystem&>(*with.system);
    auto& b = dynamic_cast<MechanicalSystem&>(*without.system);
    EXPECT_EQ(a.effects().size() + a.projections().size(),
              b.effects().size() + b.projections().size() + 1)
        << name;
    // Registered as what it is: a force adds an effect, a collider a projection.
    const bool force = std::count(forceTypes().begin(), forceTypes().end(), t) == 1;
    const bool projection = std::count(projectionTypes().begin(), projectionTypes().end(), t) == 1;
    EXPECT_NE(force, projection) << name;
    EXPECT_EQ(a.effects().size(), b.effects().size() + (force ? 1 : 0)) << name;
    EXPECT_EQ(a.projections().size(), b.projections().size() + (projection ? 1 : 0)) << name;
  }
  EXPECT_EQ(effectTypes().size(), forceTypes().size() + projectionTypes().size());
  EXPECT_THROW(effectTypeOf(typeid(int)), std::logic_error);
}

TEST(EffectRegistry, TheSpecFindsAnEffectByItsParameters) {
  SceneSpec spec;
  spec.system = ClothParams{};
  EXPECT_EQ(spec.find<WindParams>(), nullptr);
  WindParams w;
  w.speed = 3.5;
  spec.add(w);
  ASSERT_NE(spec.find<WindParams>(), nullptr);
  EXPECT_EQ(spec.find<WindParams>()->speed, 3.5);
  EXPECT_EQ(spec.effects[0].type, &windEffectType());
}

}  // namespace
}  // namespace a3
