// The strain limit's tethers against their definition: each particle is tied to the pinned
// particles nearest to it through the limited springs at rest, at that distance g (on the
// cloth's grid of structural springs r and shear springs r sqrt 2, a closed form), both pins
// where they are equally near; and a tether never binds a configuration the springs' limit
// allows (|x_i - x_p| <= sum |d| <= (1 + max) g along the path).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>
#include <vector>

#include "projections/strain_limit.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

// The shortest path from grid point (0, c) to (i, j) through structural and shear springs of a
// grid of spacing r: diagonal steps for the smaller of the two offsets, straight ones for the
// rest.
double gridDistance(int i, int j, int c, double r) {
  const int di = i, dj = std::abs(j - c);
  return r * (std::max(di, dj) - std::min(di, dj)) + std::sqrt(2.0) * r * std::min(di, dj);
}

TEST(StrainLimitTethers, TieEachParticleToItsNearestPinsAtTheirDistanceThroughTheSprings) {
  for (const int n : {9, 10}) {  // odd: a mirror column of particles equally near both pins
    ClothParams p;
    p.n = n;
    ClothSystem cloth(p);
    const StrainLimit& limit = *cloth.findProjection<StrainLimit>();
    const double r = p.width / (n - 1);
    // expected[i]: the pins (particle indices) particle i is tied to, and g.
    std::vector<std::vector<int>> expected(cloth.particleCount());
    std::vector<double> distance(cloth.particleCount());
    const int pinA = cloth.indexOf(0, 0), pinB = cloth.indexOf(0, n - 1);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const int q = cloth.indexOf(i, j);
        if (q == pinA || q == pinB) continue;
        const double a = gridDistance(i, j, 0, r), b = gridDistance(i, j, n - 1, r);
        distance[q] = std::min(a, b);
        const bool nextToA = i <= 1 && j <= 1, nextToB = i <= 1 && j >= n - 2;  // one spring
        if (a <= b * (1 + 1e-12) && !nextToA) expected[q].push_back(pinA);
        if (b <= a * (1 + 1e-12) && !nextToB) expected[q].push_back(pinB);
      }
    std::vector<std::vector<int>> found(cloth.particleCount());
    for (int k = 0; k < limit.tethers(); ++k) {
      const StrainLimit::Tether t = limit.tether(k);
      found[t.particle].push_back(t.pin);
      EXPECT_NEAR(t.length, distance[t.particle], 1e-12 * distance[t.particle])
          << "n = " << n << ", particle " << t.particle;
    }
    int both = 0;
    for (int q = 0; q < cloth.particleCount(); ++q) {
      std::sort(found[q].begin(), found[q].end());
      EXPECT_EQ(found[q], expected[q]) << "n = " << n << ", particle " << q;
      both += found[q].size() == 2;
    }
    EXPECT_EQ(both, n % 2 ? n : 0) << "n = " << n << ": the mirror column";
  }
}

// The cloth stretched down its columns to just below the limit: every vertical spring at
// (1 + max)(1 - 1e-9) of its rest length, the diagonal ones less, the horizontal ones at rest.
// Every spring is within its limit, so no tether may bind: the projection moves nothing.
TEST(StrainLimitTethers, BindNothingTheSpringsAllow) {
  ClothParams p;
  p.n = 15;
  ClothSystem cloth(p);
  const StrainLimit& limit = *cloth.findProjection<StrainLimit>();
  ASSERT_GT(limit.tethers(), 0);
  const double stretch = (1 + limit.params().max) * (1 - 1e-9);
  State s = cloth.state();
  Points x = positions(s);
  const Eigen::Vector3d top = x.col(cloth.indexOf(0, 0));
  const Eigen::Vector3d down = (x.col(cloth.indexOf(1, 0)) - top).normalized();
  for (int q = 0; q < cloth.particleCount(); ++q) {
    const double along = (x.col(q) - top).dot(down);
    x.col(q) += (stretch - 1) * along * down;
  }
  const ConstPoints stretched = positions(std::as_const(s));
  ASSERT_EQ(limit.violation(stretched), 0.0);
  EXPECT_GT(limit.maxStrain(stretched), 0.99 * limit.params().max);
  const State before = s;
  limit.project(positions(s), velocities(s), ConstPoints(nullptr, 3, 0), 0.0, 0.01);
  EXPECT_TRUE(s == before);
  EXPECT_EQ(StrainLimit::lastStats().sweeps, 1);
}

}  // namespace
}  // namespace a3
