// The debug overlays in the picture: the strain's colour scale and the arrows' scales, and a
// hanging 64 x 64 cloth coloured by its strain: red to purple by its pins, where it carries
// the most weight, blue-green where it is stretched least, in its lower half.

#include <gtest/gtest.h>

#include <cmath>

#include "overlay_style.h"
#include "snapshot.h"
#include "system/overlays.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

TEST(StrainColour, RunsFromBlueAtZeroToRedAtTheLimitAndPurpleAtTwice) {
  float rgb[3];
  render::strainColour(0.0, 0.05, rgb);
  EXPECT_GT(rgb[2], 0.9f);
  EXPECT_LT(rgb[0], 0.2f);
  render::strainColour(-0.1, 0.05, rgb);  // compressed: as unstretched
  EXPECT_GT(rgb[2], 0.9f);
  render::strainColour(0.025, 0.05, rgb);  // half the limit: green
  EXPECT_GT(rgb[1], rgb[0]);
  EXPECT_GT(rgb[1], rgb[2]);
  render::strainColour(0.05, 0.05, rgb);  // at the limit: red
  EXPECT_GT(rgb[0], 0.9f);
  EXPECT_LT(rgb[1], 0.2f);
  EXPECT_LT(rgb[2], 0.2f);
  render::strainColour(0.5, 0.05, rgb);  // far past it: purple
  EXPECT_GT(rgb[2], 0.9f);
  EXPECT_GT(rgb[0], 0.5f);
  EXPECT_LT(rgb[1], 0.2f);
}

TEST(ArrowScale, IsARoundNumberThatKeepsTheLargestArrowWithinReach) {
  EXPECT_DOUBLE_EQ(render::arrowScale(9.81, 0.6), 0.05);  // 0.6 / 9.81 = 0.061 -> 0.05 m/N
  EXPECT_DOUBLE_EQ(render::arrowScale(1.0, 0.6), 0.5);
  EXPECT_DOUBLE_EQ(render::arrowScale(0.3, 0.6), 2.0);
  EXPECT_DOUBLE_EQ(render::arrowScale(0.06, 0.6), 10.0);
  EXPECT_EQ(render::arrowScale(0.0, 0.6), 0.0);
  for (double largest : {0.013, 0.7, 3.0, 42.0, 1e4})
    EXPECT_LE(largest * render::arrowScale(largest, 0.6), 0.6 * (1 + 1e-12)) << largest;
}

bool isRedToPurple(const std::uint8_t* p) { return p[0] > 110 && p[1] < 70 && p[0] > p[1] + 60; }
bool isBlueToGreen(const std::uint8_t* p) { return std::max(p[1], p[2]) > p[0] + 30; }
bool isGrey(const std::uint8_t* p) {
  return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) < 12;
}

TEST(StrainOverlayPicture, AHangingClothIsRedByItsPinsAndBlueGreenWhereItStretchesLeast) {
  const int n = 64;
  Scene scene = findScene("cloth")->make(SceneOptions{n});
  Simulation sim(std::move(scene.system), findStepper('i')->make(), 1.0 / 30);
  sim.advance(150);  // 5 s: fallen and hanging
  Geometry g;
  sim.system().geometry(sim.system().state(), g);
  const test::Snapshot plain = test::renderGeometry(g, scene.camera, 320, 240, false);
  describeOverlays(sim.system(), kStrainOverlay, g);
  const test::Snapshot strained = test::renderGeometry(g, scene.camera, 320, 240, false);

  // Grid row 0 is pinned at columns 0 and n - 1; row n - 1 hangs free.
  auto index = [&](int i, int j) { return i * n + j; };
  auto pixel = [&](const test::Snapshot& s, int i, int j) {
    const auto q = render::projectToPixel(s.view, g.points.col(index(i, j)));
    EXPECT_TRUE(q.has_value());
    return s.image.pixel(int(std::floor(q->x())), int(std::floor(q->y())));
  };
  const int nearPins[][2] = {{2, 2}, {3, 3}, {2, n - 3}, {3, n - 4}};
  for (const auto& p : nearPins) {
    EXPECT_GT(g.overlays.strain[index(p[0], p[1])], g.overlays.strainScale);
    EXPECT_TRUE(isRedToPurple(pixel(strained, p[0], p[1]))) << p[0] << ", " << p[1];
    EXPECT_TRUE(isGrey(pixel(plain, p[0], p[1]))) << "without the overlay the cloth is white";
  }
  // The least stretched particle away from the edges lies in the lower half, which carries
  // the least weight, and is drawn at the blue-green end of the scale.
  int least = index(2, 2);
  for (int i = 2; i < n - 2; ++i)
    for (int j = 2; j < n - 2; ++j)
      if (g.overlays.strain[index(i, j)] < g.overlays.strain[least]) least = index(i, j);
  EXPECT_GT(least / n, n / 2);
  EXPECT_LT(g.overlays.strain[least], 0.75 * g.overlays.strainScale);
  EXPECT_TRUE(isBlueToGreen(pixel(strained, least / n, least % n)));
  EXPECT_TRUE(isGrey(pixel(plain, least / n, least % n)));
}

}  // namespace
}  // namespace a3
