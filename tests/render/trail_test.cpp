// The trail and the reference curve: drawn where their points project, the trail fading.

#include <gtest/gtest.h>

#include <cmath>

#include "snapshot.h"

namespace a3 {
namespace {

constexpr int kW = 320, kH = 240;

bool isOrange(const std::uint8_t* p) { return p[0] > 150 && p[1] > 70 && p[1] < 190 && p[2] < 90; }

TEST(Trail, IsDrawnThroughItsPointsAndFades) {
  // A trail along a circle of radius 1 about z, in front of the camera of the simple scene.
  const test::SceneState state = test::sceneAfter("simple", 0);
  std::vector<Eigen::Vector3d> trail;
  for (int k = 0; k <= 200; ++k) {
    const double a = 3.0 * k / 200;
    trail.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  render::DrawOptions options;
  options.trail = &trail;
  options.shadows = false;
  const test::Snapshot with = test::renderGeometry(state.geometry, state.camera, kW, kH, options);
  const test::Snapshot without = test::renderGeometry(state.geometry, state.camera, kW, kH, false);
  // Its newest part is opaque orange where it projects (sampled at the ends of its pixels'
  // neighbourhoods: a 2-pixel line covers one of any 2 × 2 block).
  auto orangeNear = [&](const render::Image& img, const Eigen::Vector3d& p) {
    const auto q = render::projectToPixel(with.view, p);
    EXPECT_TRUE(q.has_value());
    int hits = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        hits += isOrange(img.pixel(int(q->x()) + dx, int(q->y()) + dy));
    return hits;
  };
  for (int k = 190; k < 200; ++k) {
    EXPECT_GT(orangeNear(with.image, trail[k]), 0) << k;
    EXPECT_EQ(orangeNear(without.image, trail[k]), 0) << k;
  }
  // Its oldest part has faded out: no opaque orange there.
  for (int k = 0; k < 10; ++k) EXPECT_EQ(orangeNear(with.image, trail[k]), 0) << k;
}

}  // namespace
}  // namespace a3
