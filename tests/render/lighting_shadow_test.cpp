// The picture's lighting and shadows: the drape's sphere is lit on the side facing the light,
// and the floor under the cloth is darker with shadows than without.

#include <gtest/gtest.h>

#include "shadow.h"
#include "snapshot.h"

namespace a3 {
namespace {

constexpr int kW = 320, kH = 240;

/// Lit yellow: bright red and green, little blue (the unlit, inside-out sphere was near black).
bool isYellow(const std::uint8_t* p) { return p[0] > 120 && p[1] > 100 && 3 * p[2] < p[1]; }

/// The floor's greys: channels alike, neither black background nor white cloth.
bool isFloorGrey(const std::uint8_t* p) {
  const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
  return hi - lo < 16 && lo > 45 && hi < 150;
}

std::optional<Eigen::Vector2i> pixelOf(const render::View& view, const Eigen::Vector3d& p) {
  const auto q = render::projectToPixel(view, p);
  if (!q) return std::nullopt;
  const Eigen::Vector2i px(int(std::floor(q->x())), int(std::floor(q->y())));
  if (px.x() < 0 || px.y() < 0 || px.x() >= view.width || px.y() >= view.height)
    return std::nullopt;
  return px;
}

TEST(Lighting, TheDrapesSphereIsYellowOnItsLitSide) {
  // 0.3 s in, the cloth has not yet reached the sphere. The key light comes from the upper left
  // behind the viewer: the sphere's middle and its left half face it.
  const test::SceneState state = test::sceneAfter("drape", 30);
  ASSERT_EQ(state.geometry.spheres.size(), 1u);
  const test::Snapshot s = test::renderGeometry(state.geometry, state.camera, kW, kH, false);
  const SphereShape& sphere = state.geometry.spheres[0];
  const auto centre = render::projectToPixel(s.view, sphere.center);
  const auto rim = render::projectToPixel(
      s.view, sphere.center + sphere.radius * Eigen::Vector3d(s.view.view.block<1, 3>(0, 0)));
  ASSERT_TRUE(centre && rim);
  const double r = (*rim - *centre).norm();  // the sphere's radius in pixels
  ASSERT_GT(r, 10.0);
  int yellow = 0, samples = 0;
  // A small disc around the point a third of the radius left of and below the centre (the
  // cloth may cover the top).
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) {
      const int x = int(centre->x() - r / 3) + dx, y = int(centre->y() + r / 4) + dy;
      ++samples;
      yellow += isYellow(s.image.pixel(x, y));
    }
  EXPECT_EQ(yellow, samples) << "the sphere's lit side is not yellow: is it wound inside out?";
}

TEST(Shadows, FloorUnderTheClothIsDarker) {
  // The drape at 0.3 s: a flat cloth over the sphere, its shadow on the floor in front.
  const test::SceneState state = test::sceneAfter("drape", 30);
  ASSERT_TRUE(state.geometry.floorHeight.has_value());
  render::DrawOptions on, off;
  off.shadows = false;
  const test::Snapshot lit = test::renderGeometry(state.geometry, state.camera, kW, kH, on);
  const test::Snapshot unlit = test::renderGeometry(state.geometry, state.camera, kW, kH, off);
  const Eigen::Vector3d L = render::shadowLight();
  const double y0 = *state.geometry.floorHeight;
  // Where a particle's shadow falls: p - L (p_y - y0) / L_y; pulled 15% towards the middle of
  // the cloth's shadow, so that no point lies on the shadow's edge.
  auto shadowOf = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return p - L * (p.y() - y0) / L.y();
  };
  const Eigen::Vector3d middle = shadowOf(state.geometry.points.rowwise().mean());
  int visible = 0, darker = 0;
  for (Eigen::Index i = 0; i < state.geometry.points.cols(); ++i) {
    const Eigen::Vector3d q = middle + 0.85 * (shadowOf(state.geometry.points.col(i)) - middle);
    const auto px = pixelOf(lit.view, q);
    if (!px) continue;
    const std::uint8_t* a = unlit.image.pixel(px->x(), px->y());
    if (!isFloorGrey(a)) continue;  // hidden behind the cloth or the sphere
    ++visible;
    const std::uint8_t* b = lit.image.pixel(px->x(), px->y());
    darker += b[0] + 25 < a[0] && b[1] + 25 < a[1] && b[2] + 25 < a[2];
  }
  ASSERT_GT(visible, 20) << "too few shadow points are visible to judge";
  EXPECT_EQ(darker, visible);
}

TEST(Shadows, MatrixFlattensOntoTheFloorAlongTheLight) {
  const Eigen::Vector3d L = Eigen::Vector3d(0.3, 1.0, -0.2).normalized();
  const Eigen::Matrix4d M = render::planarShadow(L, -1.5);
  const Eigen::Vector3d p(0.7, 2.0, 0.4);
  const Eigen::Vector4d h = M * p.homogeneous();
  const Eigen::Vector3d q = h.head<3>() / h.w();
  EXPECT_NEAR(q.y(), -1.5, 1e-12);
  // q - p is parallel to L.
  EXPECT_NEAR((q - p).normalized().cross(L).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace a3
