// Jelly: spring counts against the formulas, and it comes to rest on the floor.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <set>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "forces/springs.h"
#include "projections/floor_collider.h"
#include "scene/scene_registry.h"
#include "systems/jelly_system.h"

namespace a3 {
namespace {

struct Dims {
  int a, b, c;
};

JellyParams withDims(const Dims& d) {
  JellyParams p;
  p.a = d.a;
  p.b = d.b;
  p.c = d.c;
  return p;
}

class JellyCounts : public ::testing::TestWithParam<Dims> {};

TEST_P(JellyCounts, MatchTheFormulasAndABruteForceCount) {
  const Dims d = GetParam();
  const JellyParams p = withDims(d);
  const JellySystem jelly(p);
  const Springs& s = *jelly.find<Springs>();
  EXPECT_EQ(s.count(SpringKind::kStructural), JellySystem::structuralCount(d.a, d.b, d.c));
  EXPECT_EQ(s.count(SpringKind::kShear), JellySystem::shearCount(d.a, d.b, d.c));
  EXPECT_EQ(s.count(SpringKind::kFlex), JellySystem::flexCount(d.a, d.b, d.c));
  // Brute force over all pairs: structural at distance 1, shear at √2 or √3, flex at 2
  // along an axis (in units of the spacing).
  int structural = 0, shear = 0, flex = 0;
  const ConstPoints x = positions(jelly.state());
  for (int i = 0; i < jelly.particleCount(); ++i) {
    for (int j = i + 1; j < jelly.particleCount(); ++j) {
      const Eigen::Vector3d g = (x.col(i) - x.col(j)) / p.spacing;
      const double d2 = g.squaredNorm();
      const int axes = (std::abs(g.x()) > 0.5) + (std::abs(g.y()) > 0.5) + (std::abs(g.z()) > 0.5);
      if (std::abs(d2 - 1) < 1e-9) ++structural;
      if ((std::abs(d2 - 2) < 1e-9 && axes == 2) || (std::abs(d2 - 3) < 1e-9 && axes == 3)) ++shear;
      if (std::abs(d2 - 4) < 1e-9 && axes == 1) ++flex;
    }
  }
  EXPECT_EQ(structural, JellySystem::structuralCount(d.a, d.b, d.c));
  EXPECT_EQ(shear, JellySystem::shearCount(d.a, d.b, d.c));
  EXPECT_EQ(flex, JellySystem::flexCount(d.a, d.b, d.c));
  // No duplicates.
  std::set<std::pair<int, int>> seen;
  for (int k = 0; k < s.size(); ++k)
    EXPECT_TRUE(
        seen.insert({std::min(s.first(k), s.second(k)), std::max(s.first(k), s.second(k))}).second);
}

// Rest lengths are the initial lengths (up to round-off), and the springs of one grid offset
// (di, dj, dk) share one rest length to the bit (their runs are uniform: springs.h).
TEST_P(JellyCounts, RestLengthsAreInitialLengthsAndOnePerOffset) {
  JellyParams p = withDims(GetParam());
  p.origin = Eigen::Vector3d(0.3, 0.7, -0.1);  // positions that do not round evenly
  const JellySystem jelly(p);
  const Springs& s = *jelly.find<Springs>();
  const ConstPoints x = positions(jelly.state());
  std::map<std::array<long, 3>, std::set<double>> restByOffset;
  for (int k = 0; k < s.size(); ++k) {
    const Eigen::Vector3d d = x.col(s.second(k)) - x.col(s.first(k));
    EXPECT_NEAR(s.restLength(k), d.norm(), 1e-15);
    const Eigen::Vector3d g = d / p.spacing;
    restByOffset[{std::lround(g.x()), std::lround(g.y()), std::lround(g.z())}].insert(
        s.restLength(k));
  }
  for (const auto& [offset, rests] : restByOffset)
    EXPECT_EQ(rests.size(), 1u) << offset[0] << " " << offset[1] << " " << offset[2];
}

INSTANTIATE_TEST_SUITE_P(Sizes, JellyCounts,
                         ::testing::Values(Dims{2, 2, 2}, Dims{3, 2, 4}, Dims{5, 5, 5}));

TEST(Jelly, SurfaceNormalsPointOutward) {
  const JellySystem jelly;
  Geometry g;
  jelly.geometry(jelly.state(), g);
  ASSERT_FALSE(g.triangles.empty());
  const Eigen::Vector3d centre = g.points.rowwise().mean();
  for (const auto& t : g.triangles) {
    const Eigen::Vector3d a = g.points.col(t[0]);
    const Eigen::Vector3d n = (g.points.col(t[1]) - a).cross(g.points.col(t[2]) - a);
    EXPECT_GT(n.dot(a - centre), 0.0);
  }
}

TEST(Jelly, SettlesOnTheFloorWithoutPassingThroughIt) {
  Scene scene = findScene("jelly")->make({});
  auto& jelly = dynamic_cast<MechanicalSystem&>(*scene.system);
  const auto* floor = jelly.findProjection<FloorCollider>();
  ASSERT_TRUE(floor);
  Simulation sim(std::move(scene.system), findStepper('r')->make(), scene.stepSize);
  const double h = sim.stepSize();
  Eigen::Matrix3Xd before;
  for (int k = 0; k < 6000; ++k) {  // 30 s
    ASSERT_TRUE(sim.step()) << *sim.divergence();
    ASSERT_LE(floor->violation(positions(jelly.state())), 1e-9) << "step " << k;
    if (k == 5799) before = positions(jelly.state());
  }
  const ConstPoints x = positions(jelly.state());
  EXPECT_NEAR(x.row(1).minCoeff(), floor->height(), 1e-9) << "it rests on the floor";
  EXPECT_LT((x - before).cwiseAbs().maxCoeff(), 1e-6) << "and has stopped moving";
  // The contact is a projection: each step gravity gives the particles above the bottom layer
  // a velocity of order h g that the next step's contact takes back, so "at rest" means
  // stationary positions with velocities below h g, not exactly zero.
  EXPECT_LT(velocities(jelly.state()).cwiseAbs().maxCoeff(), h * 9.8);
}

}  // namespace
}  // namespace a3
