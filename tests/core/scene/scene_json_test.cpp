// Scene files: round trips, the shipped files, and a message naming the field for bad ones.

#include "scene/scene_json.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "a3/mechanical_system.h"
#include "a3/stepper_registry.h"
#include "forces/springs.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

std::vector<std::string> sceneNameList() {
  std::vector<std::string> out;
  for (const SceneInfo& s : scenes()) out.emplace_back(s.name);
  return out;
}

/// The state after n steps of RK4 at the scene's size: the whole trajectory's end point.
State run(Scene scene, int n) {
  auto rk4 = findStepper('r')->make();
  for (int k = 0; k < n; ++k) {
    rk4->takeStep(*scene.system, 1e-3);
    scene.system->projectState();
  }
  return scene.system->state();
}

class EveryScene : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryScene, PrintThenParseGivesTheSameSceneAndABitIdenticalTrajectory) {
  SceneOptions o;
  o.clothSize = 6;
  const SceneSpec spec = findScene(GetParam())->spec(o);
  const std::string json = sceneToJson(spec);
  const SceneSpec back = parseScene(json, "printed");
  EXPECT_EQ(sceneToJson(back), json);
  const State a = run(buildScene(spec), 50);
  const State b = run(buildScene(back), 50);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a, b);  // exactly, not approximately
}

// Implicit Euler's preconditioner: written only when not block Jacobi, read back as written;
// the triangle scenes take multigrid from n = 48 on.
TEST(SceneJson, PreconditionerRoundTripsAndIsBlockJacobiWhenAbsent) {
  EXPECT_EQ(parseScene(R"({"system": {"type": "cloth"}})", "bare").preconditioner,
            Preconditioner::kBlockJacobi);
  SceneOptions small, large;
  small.clothSize = 47;
  large.clothSize = 48;
  for (const char* name : {"cloth-bw", "flag-bw", "drape-bw"}) {
    const SceneSpec below = findScene(name)->spec(small);
    EXPECT_EQ(below.preconditioner, Preconditioner::kBlockJacobi) << name;
    EXPECT_EQ(sceneToJson(below).find("preconditioner"), std::string::npos) << name;
    const SceneSpec above = findScene(name)->spec(large);
    EXPECT_EQ(above.preconditioner, Preconditioner::kMultigrid) << name;
    const std::string json = sceneToJson(above);
    EXPECT_NE(json.find("\"preconditioner\": \"multigrid\""), std::string::npos) << json;
    EXPECT_EQ(parseScene(json, name).preconditioner, Preconditioner::kMultigrid) << name;
  }
  EXPECT_EQ(findScene("cloth")->spec(large).preconditioner, Preconditioner::kBlockJacobi);
}

// A swing with a schedule: written only when it is not the s key's, read back as written.
TEST(SceneJson, SwingRoundTripsAndIsTheKeysWhenAbsent) {
  const SceneSpec bare = parseScene(R"({"system": {"type": "cloth"}})", "bare");
  EXPECT_EQ(bare.swing.start, SwingParams::kNever);
  EXPECT_EQ(sceneToJson(bare).find("swing"), std::string::npos);
  const SceneSpec swung = parseScene(
      R"({"system": {"type": "cloth"}, "swing": {"axis": [1, 0, 0], "period": 4, "start": 2,
          "stop": 10}})",
      "swung");
  EXPECT_EQ(swung.swing.axis, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(swung.swing.amplitude, 0.6);
  EXPECT_EQ(swung.swing.period, 4.0);
  EXPECT_EQ(swung.swing.start, 2.0);
  EXPECT_EQ(swung.swing.stop, 10.0);
  const std::string json = sceneToJson(swung);
  EXPECT_EQ(sceneToJson(parseScene(json, "printed")), json);
}

TEST_P(EveryScene, ShippedFileIsTheBuiltInScene) {
  const std::string path = std::string(A3_SOURCE_DIR) + "/scenes/" + GetParam() + ".json";
  const SceneSpec file = loadSceneFile(path);
  EXPECT_EQ(sceneToJson(file), sceneToJson(findScene(GetParam())->spec({}))) << path;
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, EveryScene, ::testing::ValuesIn(sceneNameList()),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

TEST(SceneJson, DefaultsFillInWhatAFileLeavesOut) {
  const SceneSpec s = parseScene(R"({"system": {"type": "cloth", "n": 4}})", "small.json");
  const auto& p = *s.system.get_if<ClothParams>();
  EXPECT_EQ(p.n, 4);
  EXPECT_EQ(p.kStructural, ClothParams{}.kStructural);  // no "effects": the cloth's defaults
  EXPECT_EQ(p.effectivePins().size(), 2u);
}

TEST(SceneJson, AnEffectsListNamesEverythingThatExists) {
  // Only springs: no gravity, no drag.
  const SceneSpec s = parseScene(
      R"({"system": {"type": "cloth", "n": 4},
          "effects": [{"type": "springs", "structural": 5, "shear": 0, "flex": 0}]})",
      "springs-only.json");
  const Scene scene = buildScene(s);
  const auto& m = dynamic_cast<const MechanicalSystem&>(*scene.system);
  ASSERT_EQ(m.effects().size(), 1u);
  EXPECT_EQ(m.effects()[0]->name(), "springs");
  EXPECT_EQ(m.find<Springs>()->size(), 2 * 4 * 3);  // structural only
}

struct BadScene {
  const char* label;
  const char* json;
  const char* mustSay;
};

class BadSceneFile : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneFile, NamesTheFileTheFieldAndWhatIsExpected) {
  const BadScene c = GetParam();
  try {
    parseScene(c.json, "bad.json");
    FAIL() << "accepted " << c.json;
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.json: ", 0), 0u) << what;
    EXPECT_NE(what.find(c.mustSay), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadSceneFile,
    ::testing::Values(
        BadScene{"Syntax", "{\n  \"system\": {\"type\": \"cloth\",}\n}", "line 2, column"},
        BadScene{"NumberOverflow", R"({"system": {"type": "cloth", "width": 1e999}})",
                 "number overflow"},
        BadScene{"NotAnObject", "[1, 2]", "found [1,2], expected an object"},
        BadScene{"NoSystem", "{}", "system: missing"},
        BadScene{"UnknownTopField", R"({"system": {"type": "chain"}, "colour": 1})",
                 "colour: unknown field; expected one of name, description, system"},
        BadScene{"UnknownSystemField", R"({"system": {"type": "cloth", "size": 3}})",
                 "system.size: unknown field; expected one of type, n, width"},
        BadScene{"MisspeltSystemField", R"({"system": {"type": "cloth", "widht": 2}})",
                 "system.widht: unknown field (did you mean 'width'?); expected one of"},
        BadScene{"MisspeltSystemType", R"({"system": {"type": "Clth"}})",
                 "rod-chain (did you mean 'cloth'?)"},
        BadScene{"SwingStopsBeforeItStarts",
                 R"({"system": {"type": "cloth"}, "swing": {"start": 3, "stop": 1}})",
                 "swing.stop: found 1, expected a time at or after \"start\""},
        BadScene{"SwingStopWithoutStart", R"({"system": {"type": "cloth"}, "swing": {"stop": 1}})",
                 "swing.stop: found 1, expected a stop after a \"start\""},
        BadScene{"SwingWithoutAnAxis",
                 R"({"system": {"type": "cloth"}, "swing": {"axis": [0, 0, 0]}})",
                 "swing.axis: found [0,0,0], expected a non-zero axis"},
        BadScene{"SwingOnTheSimpleSystem", R"({"system": {"type": "simple"}, "swing": {}})",
                 "swing: found {}, expected no swing: the simple system has no pins"},
        BadScene{"UnknownSystemType", R"({"system": {"type": "rope"}})",
                 "system.type: found \"rope\", expected a system type"},
        BadScene{"WrongType", R"({"system": {"type": "cloth", "n": "big"}})",
                 "system.n: found \"big\", expected a whole number"},
        BadScene{"FractionalCount", R"({"system": {"type": "cloth", "n": 2.5}})",
                 "system.n: found 2.5, expected a whole number"},
        BadScene{"ClothTooSmall", R"({"system": {"type": "cloth", "n": 1}})",
                 "system.n: found 1, expected a whole number from 2 to 1024"},
        BadScene{"NegativeMass", R"({"system": {"type": "cloth", "mass": -1}})",
                 "system.mass: found -1, expected a finite number from 1e-100 to 1e+100"},
        BadScene{"ZeroSpacing", R"({"system": {"type": "jelly", "spacing": 0}})",
                 "system.spacing: found 0, expected a finite number from 0 (exclusive) to 1e+06"},
        BadScene{"NonPositiveWidth", R"({"system": {"type": "cloth", "width": -2}})",
                 "system.width: found -2"},
        BadScene{"PinOutsideGrid",
                 R"({"system": {"type": "cloth", "n": 4, "pins": [[0, 0], [0, 4]]}})",
                 "system.pins[1]: found [0,4], expected a grid position inside the 4 x 4"},
        BadScene{"PinNotAPair", R"({"system": {"type": "cloth", "pins": [[0]]}})",
                 "system.pins[0]: found [0], expected a [row, column] pair"},
        BadScene{"VectorTooShort", R"({"system": {"type": "cloth", "origin": [0, 1]}})",
                 "system.origin: found [0,1], expected an array of 3 numbers"},
        BadScene{"UnknownEffect",
                 R"({"system": {"type": "cloth"}, "effects": [{"type": "gravity"},
                     {"type": "magnetism"}]})",
                 "effects[1].type: found \"magnetism\", expected an effect type"},
        BadScene{"EffectWithoutType", R"({"system": {"type": "cloth"}, "effects": [{}]})",
                 "effects[0].type: found null, expected an effect type"},
        BadScene{
            "NegativeRadius",
            R"({"system": {"type": "cloth"}, "effects": [{"type": "floor"},
                     {"type": "sphere", "radius": -1}]})",
            "effects[1].radius: found -1, expected a finite number from 0 (exclusive) to 1e+06"},
        BadScene{"UnknownEffectField",
                 R"({"system": {"type": "cloth"}, "effects": [{"type": "drag", "c": 1}]})",
                 "effects[0].c: unknown field; expected one of type, k"},
        BadScene{"NegativeStiffness",
                 R"({"system": {"type": "chain"}, "effects": [{"type": "springs", "k": -3}]})",
                 "effects[0].k: found -3, expected a finite number >= 0"},
        BadScene{"DuplicateEffect",
                 R"({"system": {"type": "cloth"}, "effects": [{"type": "drag"},
                     {"type": "drag"}]})",
                 "effects[1].type: found \"drag\", expected each effect at most once"},
        BadScene{"EffectsNotAList", R"({"system": {"type": "cloth"}, "effects": {}})",
                 "effects: found {}, expected an array"},
        BadScene{"EffectOnSimple",
                 R"({"system": {"type": "simple"}, "effects": [{"type": "gravity"}]})",
                 "expected no effect: the simple system takes none"},
        BadScene{"ZeroWindDirection",
                 R"({"system": {"type": "cloth"}, "effects": [{"type": "wind",
                     "direction": [0, 0, 0]}]})",
                 "effects[0].direction: found [0,0,0], expected a non-zero direction"},
        BadScene{"BadSolver", R"({"system": {"type": "cloth"}, "solver": "z"})",
                 "solver: found \"z\", expected a solver letter: e (Euler)"},
        BadScene{"UnknownPreconditioner",
                 R"({"system": {"type": "cloth"}, "preconditioner": "ilu"})",
                 "preconditioner: found \"ilu\", expected implicit Euler's preconditioner, one "
                 "of block-jacobi, multigrid"},
        BadScene{"PreconditionerNotAString",
                 R"({"system": {"type": "cloth"}, "preconditioner": 2})",
                 "preconditioner: found 2, expected implicit Euler's preconditioner"},
        BadScene{"ZeroStep", R"({"system": {"type": "cloth"}, "step": 0})",
                 "step: found 0, expected a finite number > 0"},
        BadScene{"BadCamera", R"({"system": {"type": "cloth"}, "camera": {"fovy": 200}})",
                 "camera.fovy: found 200"}),
    [](const auto& info) { return std::string(info.param.label); });

TEST(SceneJson, MissingFileIsASceneError) {
  EXPECT_THROW(loadSceneFile("no-such-scene.json"), SceneError);
}

}  // namespace
}  // namespace a3
