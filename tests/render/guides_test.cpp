// Geometry::guides (a bead's wire): drawn where their points project, in grey, and nowhere
// when a geometry has none.

#include <gtest/gtest.h>

#include <cmath>

#include "a3/mechanical_system.h"
#include "constraints/rod_constraint.h"
#include "snapshot.h"
#include "systems/constrained_systems.h"

namespace a3 {
namespace {

constexpr int kW = 320, kH = 240;
constexpr double kPi = 3.14159265358979323846;

// The guides' grey (0.62, 0.64, 0.68), blue a little above red, give or take the fog.
bool isGrey(const std::uint8_t* p) {
  return p[0] > 110 && p[2] > 120 && p[2] >= p[0] && p[2] - p[0] < 40 && p[1] >= p[0];
}

TEST(Guides, TheBeadsWireIsDrawnWhereItProjects) {
  BeadParams p;
  p.centre = Eigen::Vector3d(0, 0, 0);
  auto bead = makeBead(p);
  Geometry g;
  bead->geometry(bead->state(), g);
  CameraSpec camera;  // facing the wire's plane (z = 0) from +z
  camera.pitch = 0.0;
  render::DrawOptions options;
  options.shadows = false;
  const test::Snapshot with = test::renderGeometry(g, camera, kW, kH, options);
  Geometry bare = g;
  bare.guides.clear();
  const test::Snapshot without = test::renderGeometry(bare, camera, kW, kH, options);
  // Points of the wire away from the bead (which sits at angle π/2 from the bottom, on +x).
  int drawn = 0, blank = 0;
  for (int k = 0; k < 12; ++k) {
    const double a = kPi * (0.6 + k / 10.0);  // from up-left round to below-right
    const Eigen::Vector3d point =
        p.centre + p.radius * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    const auto q = render::projectToPixel(with.view, point);
    ASSERT_TRUE(q.has_value());
    int hits = 0, hitsWithout = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        hits += isGrey(with.image.pixel(int(q->x()) + dx, int(q->y()) + dy));
        hitsWithout += isGrey(without.image.pixel(int(q->x()) + dx, int(q->y()) + dy));
      }
    drawn += hits > 0;
    blank += hitsWithout == 0;
  }
  EXPECT_EQ(drawn, 12);
  EXPECT_EQ(blank, 12);
}

// A rod to a fixed point: the rod is wider than a hairline and its anchor is marked, a grey
// disc of several pixels across where the fixed point projects.
TEST(Guides, ARodsAnchorIsMarked) {
  auto owned = std::make_unique<MechanicalSystem>("rod");
  owned->addParticle(Eigen::Vector3d(0.5, 0, 0), 1.0);
  owned->addRigidConstraint(std::make_unique<RodConstraint>(0, Eigen::Vector3d(-0.5, 0, 0), 1.0));
  owned->finalize();
  Geometry g;
  owned->geometry(owned->state(), g);
  ASSERT_EQ(g.anchors.size(), 1u);
  EXPECT_EQ(g.anchors[0], Eigen::Vector3d(-0.5, 0, 0));
  CameraSpec camera;
  camera.pitch = 0.0;
  render::DrawOptions options;
  options.shadows = false;
  const test::Snapshot s = test::renderGeometry(g, camera, kW, kH, options);
  const auto anchor = render::projectToPixel(s.view, g.anchors[0]);
  ASSERT_TRUE(anchor.has_value());
  // Grey two pixels above and below the anchor: a mark (6.6 px across at this size), not the
  // rod's line (2.5 px wide, horizontal here).
  for (const int dy : {-2, 2}) {
    const std::uint8_t* px = s.image.pixel(int(anchor->x()), int(anchor->y()) + dy);
    EXPECT_TRUE(isGrey(px)) << dy << ": " << int(px[0]) << " " << int(px[1]) << " " << int(px[2]);
  }
  // Halfway along the rod, grey one pixel above and below its centre line.
  const auto mid = render::projectToPixel(s.view, Eigen::Vector3d(0, 0, 0));
  ASSERT_TRUE(mid.has_value());
  int grey = 0;
  for (const int dy : {-1, 0, 1}) grey += isGrey(s.image.pixel(int(mid->x()), int(mid->y()) + dy));
  EXPECT_GE(grey, 2);
}

}  // namespace
}  // namespace a3
