// --scene and --print-scene from the command line.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include "run_command.h"

namespace a3::test {
namespace {

Result runHeadless(const std::string& args) {
  return runCommand(std::string(A3_HEADLESS) + " " + args);
}

std::string tempPath(const std::string& name) { return tmpPath(name); }

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> shippedScenes() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::string(A3_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class SceneRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneRoundTrip, PrintSceneThenSceneGivesABitIdenticalTrajectory) {
  const std::string name = GetParam();
  const std::string json = tempPath("roundtrip-" + name + ".json");
  const Result printed = runHeadless("r --system " + name + " --size 5 --print-scene");
  ASSERT_EQ(printed.status, 0) << printed.out;
  writeFile(json, printed.out);
  const std::string a = tempPath("roundtrip-" + name + "-system.csv");
  const std::string b = tempPath("roundtrip-" + name + "-scene.csv");
  const Result fromSystem =
      runHeadless("r 0.0002 --system " + name + " --size 5 --steps 40 --csv " + a);
  const Result fromScene = runHeadless("r 0.0002 --scene " + json + " --steps 40 --csv " + b);
  ASSERT_EQ(fromSystem.status, 0) << fromSystem.out;
  ASSERT_EQ(fromScene.status, 0) << fromScene.out;
  const std::string csv = slurp(a);
  EXPECT_GT(csv.size(), 200u);
  EXPECT_EQ(csv, slurp(b));
}

TEST_P(SceneRoundTrip, ShippedFileRunsAndPrintsItselfBack) {
  const std::string file = std::string(A3_SOURCE_DIR) + "/scenes/" + GetParam() + ".json";
  const Result printed = runHeadless("r --scene " + file + " --print-scene");
  ASSERT_EQ(printed.status, 0) << printed.out;
  EXPECT_EQ(printed.out, slurp(file));
}

INSTANTIATE_TEST_SUITE_P(Shipped, SceneRoundTrip, ::testing::ValuesIn(shippedScenes()),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

TEST(SceneCli, BadSceneFileExitsTwoNamingTheFileAndTheField) {
  const std::string path = tempPath("bad-radius.json");
  writeFile(path, R"({"system": {"type": "cloth"},
    "effects": [{"type": "gravity"}, {"type": "sphere", "radius": -1}]})");
  const Result r = runHeadless("r --scene " + path + " --steps 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(
      r.out.find(
          path +
          ": effects[1].radius: found -1, expected a finite number from 0 (exclusive) to 1e+06"),
      std::string::npos)
      << r.out;
}

TEST(SceneCli, AConstraintThatCannotBeBuiltExitsTwoNamingTheFileAndTheEntry) {
  const std::string path = tempPath("bad-rod.json");
  writeFile(path, R"({"system": {"type": "chain"},
    "constraints": [{"type": "rod", "particle": 0, "point": [0, 1, 0]}]})");
  const Result r = runHeadless("r --scene " + path + " --steps 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(path + ": constraints[0] (rod): particle 0 starts where"), std::string::npos)
      << r.out;
}

TEST(SceneCli, SyntaxErrorGivesLineAndColumn) {
  const std::string path = tempPath("bad-syntax.json");
  writeFile(path, "{\n  \"system\": {\"type\": \"cloth\"\n}\n");
  const Result r = runHeadless("r --scene " + path + " --steps 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(path + ": parse error at line 4, column 1"), std::string::npos) << r.out;
}

TEST(SceneCli, MissingFileAndSceneWithSystemAreErrors) {
  Result r = runHeadless("r --scene no-such-file.json --steps 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("cannot read scene file 'no-such-file.json'"), std::string::npos) << r.out;
  r = runHeadless("r --scene x.json --system cloth --steps 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("excludes"), std::string::npos) << r.out;
}

TEST(SceneCli, SceneDefaultStepIsUsedForItsOwnSolver) {
  const Result r = runHeadless("r --system jelly --steps 2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("h=0.005 "), std::string::npos) << r.out;  // the jelly's own step
}

}  // namespace
}  // namespace a3::test
