// A scene's "constraints" list and its "drift" control: every registered constraint type
// reads, prints and is added to the built system through its one description; the
// demonstration systems built from scenes are the ones their make functions build.

#include <gtest/gtest.h>

#include <cmath>

#include "a3/mechanical_system.h"
#include "a3/simulation.h"
#include "constraints/constraint_type.h"
#include "constraints/rigid_constraints.h"
#include "constraints/rigid_projection.h"
#include "constraints/rod_constraint.h"
#include "scene/scene_builder.h"
#include "scene/scene_json.h"
#include "scene/scene_registry.h"
#include "scene_error.h"
#include "steppers/rk4.h"
#include "systems/chain_system.h"
#include "systems/cloth_system.h"
#include "systems/constrained_systems.h"

namespace a3 {
namespace {

std::string errorOf(const std::string& text) { return test::sceneErrorOf(text); }

MechanicalSystem& mechanical(Scene& scene) {
  return dynamic_cast<MechanicalSystem&>(*scene.system);
}

// The largest |C| / scale over the rigid constraints of s at its current state.
double violation(MechanicalSystem& s) {
  const State& X = s.state();
  const int n = s.particleCount();
  const ConstPoints x(X.data(), 3, n), v(X.data() + 3 * n, 3, n);
  RigidConstraints& rigid = s.rigidConstraints();
  rigid.evaluate(x, v);
  double worst = 0;
  for (int k = 0; k < rigid.rows(); ++k) worst = std::max(worst, std::abs(rigid.row(k).c));
  return worst;
}

// One entry of each type, on a 4 x 4 cloth (16 particles).
const char* kEntry[] = {
    R"({"type": "rod", "particle": 3, "point": [0, 2, 0]})",
    R"({"type": "circle", "particle": 5, "centre": [0, 0, 0], "radius": 0.5})",
    R"({"type": "plane", "particle": 7, "point": [0, 0, 0], "normal": [0, 1, 0]})",
    R"({"type": "line", "particle": 9, "point": [0, 0, 0], "direction": [1, 0, 0]})",
};

TEST(ConstraintRegistry, EveryTypeReadsPrintsAndAddsOneConstraintToTheSystem) {
  ASSERT_EQ(constraintTypes().size(), std::size(kEntry));
  for (std::size_t k = 0; k < constraintTypes().size(); ++k) {
    const ConstraintType* t = constraintTypes()[k];
    EXPECT_EQ(findConstraintType(t->name), t);
    EXPECT_EQ(&constraintTypeOf(t->params), t);
    EXPECT_NE(constraintTypeNames().find(t->name), std::string::npos);
    const SceneSpec spec = parseScene(
        std::string(R"({"system": {"type": "cloth", "n": 4}, "constraints": [)") + kEntry[k] + "]}",
        "t.json");
    ASSERT_EQ(spec.constraints.size(), 1u);
    EXPECT_EQ(spec.constraints[0].type, t);
    EXPECT_TRUE(spec.hasRigidConstraints());
    const std::string printed = sceneToJson(spec);
    EXPECT_EQ(sceneToJson(parseScene(printed, "p.json")), printed) << t->name;
    EXPECT_NE(printed.find("\"drift\""), std::string::npos) << printed;
    Scene scene = buildScene(spec);
    MechanicalSystem& s = mechanical(scene);
    ASSERT_EQ(s.rigidConstraints().list().size(), 1u) << t->name;
    EXPECT_EQ(s.rigidConstraints().list()[0]->name(), t->name);
    // The default drift control projects the start onto the constraint.
    EXPECT_NE(s.findProjection<RigidProjection>(), nullptr);
    EXPECT_LT(violation(s), 1e-12) << t->name;
  }
  EXPECT_THROW(constraintTypeOf(typeid(int)), std::logic_error);
}

TEST(ConstraintRegistry, ASystemWithoutConstraintsHasNoneAndPrintsNoDrift) {
  const SceneSpec spec = parseScene(R"({"system": {"type": "cloth", "n": 4}})", "t.json");
  EXPECT_FALSE(spec.hasRigidConstraints());
  EXPECT_EQ(sceneToJson(spec).find("drift"), std::string::npos);
  EXPECT_EQ(sceneToJson(spec).find("constraints"), std::string::npos);
  Scene scene = buildScene(spec);
  EXPECT_TRUE(mechanical(scene).rigidConstraints().empty());
  EXPECT_EQ(mechanical(scene).findProjection<RigidProjection>(), nullptr);
}

TEST(ConstraintRegistry, ARodWithoutALengthTakesTheDistanceAtTheStart) {
  // The chain's particles start 0.5 apart along x from (0, 1, 0) (ChainParams).
  const SceneSpec spec = parseScene(R"({"system": {"type": "chain"},
      "effects": [{"type": "gravity"}],
      "constraints": [{"type": "rod", "particle": 1, "other": 0},
                      {"type": "rod", "particle": 3, "other": 2, "length": 0.25}]})",
                                    "t.json");
  Scene scene = buildScene(spec);
  const auto& list = mechanical(scene).rigidConstraints().list();
  ASSERT_EQ(list.size(), 2u);
  const ChainSystem& chain = dynamic_cast<const ChainSystem&>(*scene.system);
  const double start = (chain.initialPosition(1) - chain.initialPosition(0)).norm();
  EXPECT_DOUBLE_EQ(dynamic_cast<const RodConstraint&>(*list[0]).length(), start);
  EXPECT_EQ(dynamic_cast<const RodConstraint&>(*list[1]).length(), 0.25);
  // The printed scene keeps "length" only where the file gave it.
  const std::string printed = sceneToJson(spec);
  EXPECT_EQ(printed.find("\"length\""), printed.rfind("\"length\"")) << printed;
}

TEST(ConstraintRegistry, ListedConstraintsHoldWithTheProjectionAndDriftWithout) {
  // A falling cloth with one corner on a rod to a fixed point and one on a wire: the
  // projection keeps both on their constraints to round-off over 2 s.
  SceneSpec spec = parseScene(R"({"system": {"type": "cloth", "n": 6,
      "pins": []}, "effects": [{"type": "gravity"}, {"type": "springs"}],
      "constraints": [{"type": "rod", "particle": 0, "point": [-1, 1.5, -1]},
                      {"type": "line", "particle": 5, "point": [1, 1, -1],
                       "direction": [0, 0, 1]}]})",
                              "t.json");
  for (const bool project : {true, false}) {
    spec.drift.project = project;
    Scene scene = buildScene(spec);
    auto& s = mechanical(scene);
    EXPECT_EQ(s.findProjection<RigidProjection>() != nullptr, project);
    Simulation sim(std::move(scene.system), std::make_unique<RK4>(), 0.005);
    for (int k = 0; k < 400; ++k) ASSERT_TRUE(sim.step()) << *sim.divergence();
    EXPECT_TRUE(s.state().allFinite());
    // Without the projection (and without feedback) the same run drifts measurably.
    if (project)
      EXPECT_LT(violation(s), 1e-10);
    else
      EXPECT_GT(violation(s), 1e-9);
  }
}

TEST(ConstraintRegistry, TheDriftControlReadsPrintsAndReachesTheConstraints) {
  const SceneSpec spec = parseScene(R"({"system": {"type": "bead"},
      "drift": {"stiffness": 50, "damping": 10, "project": false}})",
                                    "t.json");
  EXPECT_EQ(spec.drift.stiffness, 50);
  EXPECT_EQ(spec.drift.damping, 10);
  EXPECT_FALSE(spec.drift.project);
  const std::string printed = sceneToJson(spec);
  EXPECT_EQ(sceneToJson(parseScene(printed, "p.json")), printed);
  Scene scene = buildScene(spec);
  MechanicalSystem& s = mechanical(scene);
  EXPECT_EQ(s.rigidConstraints().stiffness(), 50);
  EXPECT_EQ(s.rigidConstraints().damping(), 10);
  EXPECT_EQ(s.findProjection<RigidProjection>(), nullptr);
}

TEST(ConstraintRegistry, BadEntriesNameTheFileTheFieldAndWhatWasExpected) {
  const std::string cloth = R"({"system": {"type": "cloth", "n": 4}, "constraints": )";
  EXPECT_NE(errorOf(cloth + R"([{"type": "rod", "particle": 16, "point": [0, 0, 0]}]})")
                .find("t.json: constraints[0].particle: found 16, expected a whole number from 0 "
                      "to 15"),
            std::string::npos)
      << errorOf(cloth + R"([{"type": "rod", "particle": 16, "point": [0, 0, 0]}]})");
  const std::string unknown = errorOf(cloth + R"([{"type": "spring"}]})");
  for (const ConstraintType* t : constraintTypes())
    EXPECT_NE(unknown.find(t->name), std::string::npos) << unknown;
  EXPECT_NE(errorOf(cloth + R"({"type": "rod"}})").find("expected an array of constraint objects"),
            std::string::npos);
  EXPECT_NE(errorOf(cloth + R"([{"type": "rod", "particle": 1}]})").find("constraints[0].point"),
            std::string::npos);
  EXPECT_NE(errorOf(cloth + R"([{"type": "rod", "particle": 1, "other": 1}]})")
                .find("a particle other than"),
            std::string::npos);
  EXPECT_NE(errorOf(cloth + R"([{"type": "rod", "particle": 1, "other": 2, "point": [0,0,0]}]})")
                .find("constraints[0].point"),
            std::string::npos);
  EXPECT_NE(
      errorOf(cloth + R"([{"type": "plane", "normal": [0, 0, 0]}]})").find("constraints[0].normal"),
      std::string::npos);
  EXPECT_NE(errorOf(cloth + R"([{"type": "circle", "radius": -1}]})").find("constraints[0].radius"),
            std::string::npos);
  EXPECT_NE(errorOf(cloth + R"([{"type": "line", "length": 2}]})").find("constraints[0].length"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"system": {"type": "simple"}, "constraints": [{"type": "rod"}]})")
                .find("the simple system takes none"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"system": {"type": "bead"}, "drift": {"stiffness": -1}})")
                .find("drift.stiffness"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"system": {"type": "bead"}, "drift": {"kp": 1}})").find("drift.kp"),
            std::string::npos);
}

TEST(ConstraintRegistry, AConstraintTheBuilderRefusesIsNamedByItsPlaceInTheList) {
  // Particle 0 of the chain starts at (0, 1, 0): a rod from there to there has no length.
  const SceneSpec spec = parseScene(R"({"system": {"type": "chain"}, "constraints": [
      {"type": "plane", "particle": 1},
      {"type": "rod", "particle": 0, "point": [0, 1, 0]}]})",
                                    "t.json");
  try {
    buildScene(spec);
    FAIL() << "built";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("constraints[1] (rod): particle 0 starts where"),
              std::string::npos)
        << e.what();
  }
}

// The built-in scenes of the demonstrations step bit for bit like their make functions with
// the same drift control.
TEST(ConstraintRegistry, TheDemonstrationScenesAreTheirMakeFunctions) {
  struct Case {
    const char* scene;
    std::unique_ptr<MechanicalSystem> made;
  };
  std::vector<Case> cases;
  cases.push_back({"bead", makeBead()});
  cases.push_back({"rod-pendulum", makeRodPendulum()});
  cases.push_back({"double-pendulum", makeDoublePendulum()});
  cases.push_back({"rod-chain", makeRodChain()});
  cases.push_back({"rope", makeRodChain(RodChainParams::rope())});
  for (Case& c : cases) {
    const SceneInfo* info = findScene(c.scene);
    ASSERT_NE(info, nullptr) << c.scene;
    const SceneSpec spec = info->spec(SceneOptions{});
    EXPECT_TRUE(spec.hasRigidConstraints());
    const std::string printed = sceneToJson(spec);
    Scene scene = buildScene(parseScene(printed, "p.json"));
    MechanicalSystem& s = mechanical(scene);
    ASSERT_EQ(s.particleCount(), c.made->particleCount()) << c.scene;
    ASSERT_EQ(s.rigidConstraints().rows(), c.made->rigidConstraints().rows()) << c.scene;
    ASSERT_NE(s.findProjection<RigidProjection>(), nullptr);
    RK4 a, b;
    for (int k = 0; k < 50; ++k) {
      a.takeStep(s, spec.stepSize);
      b.takeStep(*c.made, spec.stepSize);
    }
    EXPECT_EQ(s.state(), c.made->state()) << c.scene;
  }
}

}  // namespace
}  // namespace a3
