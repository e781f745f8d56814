// A small golden picture per built-in system, compared with a tolerance.
//
// Tolerance: a pixel counts as different when one of its channels differs by more than 24 of
// 255 levels, and a picture passes when at most 0.25% of its pixels (48 of 160 × 120) differ.
// Why: llvmpipe is deterministic for one Mesa build, but another build or CPU (a different
// SIMD width) may round a few levels of shading and flip pixels along edges; those changes are
// small and sparse. A real change is neither: moving the camera by 2° shifts every edge (far more
// than 48 pixels, checked below), a different light or material moves the shading of the whole
// cloth by more than 24 levels, and the simple system's single particle is 36 pixels, so moving
// it changes 72.
//
// Regenerate after an intended change of the picture: A3_UPDATE_GOLDEN=1 ctest -R Golden, then
// look at the files in tests/render/golden/ before committing them.

#include <gtest/gtest.h>

#include <cstdlib>

#include "snapshot.h"

namespace a3 {
namespace {

constexpr int kW = 160, kH = 120;
constexpr int kLevels = 24;
constexpr long kMaxDiffering = kW * kH / 400;  // 0.25%

struct GoldenCase {
  const char* scene;
  long steps;
  bool wireframe;
  const char* file;
  friend void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.file; }
};

const GoldenCase kCases[] = {
    {"simple", 20, false, "simple.png"},
    {"pendulum", 60, false, "pendulum.png"},
    {"chain", 60, false, "chain.png"},
    {"cloth", 200, false, "cloth.png"},
    {"cloth", 200, true, "cloth-wireframe.png"},
    {"flag", 200, false, "flag.png"},
    {"drape", 300, false, "drape.png"},
    {"jelly", 200, false, "jelly.png"},
    {"stiff-cloth", 30, false, "stiff-cloth.png"},
    {"cloth-bw", 200, false, "cloth-bw.png"},
    {"flag-bw", 200, false, "flag-bw.png"},
    {"drape-bw", 300, false, "drape-bw.png"},
};

std::string goldenPath(const char* file) { return std::string(A3_GOLDEN_DIR) + "/" + file; }

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesTheCommittedPicture) {
  const GoldenCase c = GetParam();
  const test::Snapshot s = test::renderScene(c.scene, c.steps, kW, kH, c.wireframe);
  const std::string path = goldenPath(c.file);
  if (const char* update = std::getenv("A3_UPDATE_GOLDEN"); update && *update == '1') {
    ASSERT_TRUE(render::writePng(path, s.image)) << path;
    GTEST_SKIP() << "wrote " << path;
  }
  const render::Image golden = render::readPng(path);
  ASSERT_EQ(golden.width, kW) << "missing or wrong golden picture " << path;
  ASSERT_EQ(golden.height, kH) << path;
  const long differing = test::pixelsDiffering(s.image, golden, kLevels);
  EXPECT_LE(differing, kMaxDiffering)
      << c.scene << ": " << differing << " pixels differ from " << path;
}

INSTANTIATE_TEST_SUITE_P(EverySystem, Golden, ::testing::ValuesIn(kCases), [](const auto& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('.'));
  for (char& ch : name)
    if (ch == '-') ch = '_';
  return name;
});

// The tolerance is not so loose that real changes pass.
TEST(GoldenTolerance, RejectsATurnedCamera) {
  for (const char* scene : {"chain", "cloth"}) {
    const test::Snapshot a = test::renderScene(scene, 60, kW, kH, false);
    const test::Snapshot b = test::renderScene(scene, 60, kW, kH, false, 2.0);
    EXPECT_GT(test::pixelsDiffering(a.image, b.image, kLevels), kMaxDiffering) << scene;
  }
}

TEST(GoldenTolerance, RejectsAMovedParticle) {
  // The simple system's particle a little later: 0.2 rad further along its circle.
  const test::Snapshot a = test::renderScene("simple", 20, kW, kH, false);
  const test::Snapshot b = test::renderScene("simple", 24, kW, kH, false);
  EXPECT_GT(test::pixelsDiffering(a.image, b.image, kLevels), kMaxDiffering);
}

TEST(GoldenTolerance, RejectsTheOtherDrawingMode) {
  const test::Snapshot a = test::renderScene("cloth", 200, kW, kH, false);
  const test::Snapshot b = test::renderScene("cloth", 200, kW, kH, true);
  EXPECT_GT(test::pixelsDiffering(a.image, b.image, kLevels), kMaxDiffering);
}

}  // namespace
}  // namespace a3
