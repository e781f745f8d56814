// Headless pictures of the cloth: size, content, where the camera puts it, determinism.

#include "snapshot.h"

#include <gtest/gtest.h>

#include <set>

#include "systems/cloth_system.h"

namespace a3 {
namespace {

constexpr int kW = 320, kH = 240;
constexpr long kSteps = 200;  // 2 s of RK4 at h = 0.01: the cloth has fallen and hangs

bool isBackground(const std::uint8_t* p) { return p[0] < 40 && p[1] < 40 && p[2] < 50; }

/// Smooth shading paints the cloth white-grey: bright, and the three channels alike.
bool isClothWhite(const std::uint8_t* p) {
  const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
  return lo > 90 && hi - lo < 12;
}

/// The pixel a world point lands on, which must lie inside the picture.
Eigen::Vector2i pixelOf(const render::View& view, const Eigen::Vector3d& p) {
  const auto q = render::projectToPixel(view, p);
  EXPECT_TRUE(q.has_value());
  const Eigen::Vector2i px(int(std::floor(q->x())), int(std::floor(q->y())));
  EXPECT_GE(px.x(), 0);
  EXPECT_GE(px.y(), 0);
  EXPECT_LT(px.x(), view.width);
  EXPECT_LT(px.y(), view.height);
  return px;
}

class ClothSnapshot : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    smooth_ = new test::Snapshot(test::renderScene("cloth", kSteps, kW, kH, false));
    wire_ = new test::Snapshot(test::renderScene("cloth", kSteps, kW, kH, true));
  }
  static void TearDownTestSuite() {
    delete smooth_;
    delete wire_;
  }
  static test::Snapshot* smooth_;
  static test::Snapshot* wire_;
};
test::Snapshot* ClothSnapshot::smooth_ = nullptr;
test::Snapshot* ClothSnapshot::wire_ = nullptr;

TEST_F(ClothSnapshot, HasTheRequestedSize) {
  for (const test::Snapshot* s : {smooth_, wire_}) {
    EXPECT_EQ(s->image.width, kW);
    EXPECT_EQ(s->image.height, kH);
    EXPECT_EQ(s->image.rgba.size(), std::size_t(kW) * kH * 4);
  }
}

TEST_F(ClothSnapshot, IsNotBlank) {
  for (const test::Snapshot* s : {smooth_, wire_}) {
    std::set<std::uint32_t> colours;
    long background = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const std::uint8_t* p = s->image.pixel(x, y);
        colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
        background += isBackground(p);
      }
    EXPECT_GT(colours.size(), 50u);  // shading, floor, fog: many colours
    EXPECT_LT(background, long(kW) * kH * 3 / 4);
    EXPECT_GT(background, 0);  // and sky above the floor
  }
}

TEST_F(ClothSnapshot, SmoothClothCoversItsProjectedParticles) {
  // Every interior particle, projected with the renderer's own matrices, lands on a white
  // pixel of the shaded cloth (its neighbourhood is cloth on all sides).
  const ClothSystem cloth;
  int checked = 0, white = 0;
  for (int i = 2; i < cloth.n() - 2; i += 2)
    for (int j = 2; j < cloth.n() - 2; j += 2) {
      const Eigen::Vector2i px =
          pixelOf(smooth_->view, smooth_->geometry.points.col(cloth.indexOf(i, j)));
      ++checked;
      white += isClothWhite(smooth_->image.pixel(px.x(), px.y()));
    }
  EXPECT_EQ(white, checked);
}

TEST_F(ClothSnapshot, PinnedCornersAreDrawnWhereTheyProject) {
  const ClothSystem cloth;
  for (int j : {0, cloth.n() - 1}) {
    for (const test::Snapshot* s : {smooth_, wire_}) {
      const Eigen::Vector2i px = pixelOf(s->view, s->geometry.points.col(cloth.indexOf(0, j)));
      const std::uint8_t* p = s->image.pixel(px.x(), px.y());
      // Pinned particles are magenta: strong red and blue, little green.
      EXPECT_GT(p[0], 200) << "column " << j;
      EXPECT_LT(p[1], 100) << "column " << j;
      EXPECT_GT(p[2], 180) << "column " << j;
    }
  }
}

TEST_F(ClothSnapshot, WireframeShowsParticlesAndGapsBetweenSprings) {
  const ClothSystem cloth;
  // A free particle is a cyan point.
  const Eigen::Vector2i px = pixelOf(wire_->view, wire_->geometry.points.col(cloth.indexOf(7, 7)));
  const std::uint8_t* p = wire_->image.pixel(px.x(), px.y());
  EXPECT_LT(p[0], 120);
  EXPECT_GT(p[1], 180);
  EXPECT_GT(p[2], 200);
  // Inside the cloth's outline the wireframe leaves most pixels unpainted (not cloth-white).
  int white = 0, checked = 0;
  for (int i = 2; i < cloth.n() - 2; i += 2)
    for (int j = 2; j < cloth.n() - 2; j += 2) {
      // Halfway between four particles: the centre of a cell.
      const Eigen::Vector3d c = 0.25 * (wire_->geometry.points.col(cloth.indexOf(i, j)) +
                                        wire_->geometry.points.col(cloth.indexOf(i + 1, j)) +
                                        wire_->geometry.points.col(cloth.indexOf(i, j + 1)) +
                                        wire_->geometry.points.col(cloth.indexOf(i + 1, j + 1)));
      const Eigen::Vector2i q = pixelOf(wire_->view, c);
      const Eigen::Vector2i q2 = pixelOf(smooth_->view, c);
      ++checked;
      white += isClothWhite(wire_->image.pixel(q.x(), q.y()));
      EXPECT_TRUE(isClothWhite(smooth_->image.pixel(q2.x(), q2.y())));
    }
  EXPECT_LT(white, checked / 2);
}

TEST_F(ClothSnapshot, SmoothAndWireframeDiffer) {
  EXPECT_GT(test::pixelsDiffering(smooth_->image, wire_->image, 24), long(kW) * kH / 20);
}

TEST_F(ClothSnapshot, TwoRunsAreIdentical) {
  const test::Snapshot again = test::renderScene("cloth", kSteps, kW, kH, false);
  EXPECT_EQ(again.image.rgba, smooth_->image.rgba);
}

// The floor's checkerboard is fixed in the world: a cloth whose centre moves by round-off from
// just left of x = 0 to just right of it (a symmetric scene's centre is 0 up to round-off)
// must not swap the floor's colours.
TEST(FloorSnapshot, StaysPutWhenTheSceneCentreCrossesACellLine) {
  const Scene scene = findScene("cloth")->make(SceneOptions{});
  Geometry g;
  scene.system->geometry(scene.system->state(), g);
  auto shifted = [&](double centreX) {
    Geometry h = g;
    h.points.row(0).array() += centreX - g.points.row(0).mean();
    return test::renderGeometry(h, scene.camera, kW, kH, false);
  };
  const test::Snapshot left = shifted(-1e-9), right = shifted(1e-9);
  EXPECT_LE(test::pixelsDiffering(left.image, right.image, 24), long(kW) * kH / 400);
}

}  // namespace
}  // namespace a3
