// The block Gauss-Seidel projection of distance rows over paths.

#include "constraints/distance_projector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace a3 {
namespace {

// Two particles on the x axis, the second at (length, 0, 0).
Eigen::Matrix3Xd pairAt(double length) {
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 2);
  x(0, 1) = length;
  return x;
}

// A substep of h at x: begin, then one sweep from x0.
void substep(DistanceProjector& p, Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& x0, double h) {
  const Eigen::Index n = x.cols();
  p.begin(h, Points(x.data(), 3, n), 0.5);
  p.sweep(Points(x.data(), 3, n), ConstPoints(x0.data(), 3, n));
}

// The rows of a grid with diagonals and a tether at each particle fall into forests of paths:
// every row once; within a path, row k's second particle is row k + 1's first; no particle that
// moves is in two paths of one forest, or twice in a path.
TEST(DistanceProjector, SplitsTheRowsIntoForestsOfDisjointPaths) {
  const int n = 10;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n * n);
  w[0] = 0;
  std::vector<DistanceRow> rows;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * n + j;
      if (j + 1 < n) rows.push_back({a, a + 1, 1, 0, 0, false});
      if (i + 1 < n) rows.push_back({a, a + n, 1, 0, 0, false});
      if (i + 1 < n && j + 1 < n) rows.push_back({a, a + n + 1, 1.4, 0, 0, false});
      if (a != 0) rows.push_back({a, 0, 5, 0, 0, true});  // a tether to the pin
    }
  DistanceProjector p;
  p.build(rows, w);
  ASSERT_EQ(p.rows(), static_cast<int>(rows.size()));
  std::vector<int> seenRows(rows.size(), 0);
  for (int f = 0; f < p.forests(); ++f) {
    std::vector<int> inForest(n * n, 0);
    for (int q = p.forestStart(f); q < p.forestStart(f + 1); ++q) {
      for (int k = p.pathStart(q); k < p.pathStart(q + 1); ++k) {
        const DistanceRow r = p.row(k);
        if (k + 1 < p.pathStart(q + 1)) {
          EXPECT_EQ(r.j, p.row(k + 1).i) << "path " << q << " row " << k;
        }
        for (int e : {r.i, r.j}) {
          if (w[e] > 0) ++inForest[e];
        }
        for (std::size_t s = 0; s < rows.size(); ++s) {
          const bool same = rows[s].rest == r.rest && ((rows[s].i == r.i && rows[s].j == r.j) ||
                                                       (rows[s].i == r.j && rows[s].j == r.i));
          if (same) ++seenRows[s];
        }
      }
    }
    for (int e = 0; e < n * n; ++e)
      EXPECT_LE(inForest[e], 2) << "forest " << f << " particle " << e;
  }
  for (std::size_t s = 0; s < rows.size(); ++s) EXPECT_EQ(seenRows[s], 1) << "row " << s;
  // 7 rows at most meet at a particle: greedy placement needs at least 4 forests, and stays
  // within twice that.
  EXPECT_LE(p.forests(), 8);
}

// A straight chain of rigid rows from a pin, each stretched by 10%, is met in one sweep: its
// path is solved at once (one row at a time, a correction crosses one row a sweep).
TEST(DistanceProjector, AStraightChainIsMetInOneSweep) {
  const int m = 20;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(m + 1);
  w[0] = 0;
  std::vector<DistanceRow> rows;
  for (int k = 0; k < m; ++k) rows.push_back({k, k + 1, 1.0, 0.0, 0.0, false});
  DistanceProjector p;
  p.build(rows, w);
  EXPECT_EQ(p.paths(), 1);
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, m + 1);
  for (int k = 0; k <= m; ++k) x(0, k) = 1.1 * k;
  const Eigen::Matrix3Xd x0 = x;
  substep(p, x, x0, 0.01);
  for (int k = 0; k < m; ++k) EXPECT_NEAR(x(0, k + 1) - x(0, k), 1.0, 1e-12) << "row " << k;
  EXPECT_EQ(x(0, 0), 0.0);
}

// Straight chains of 1 to 9 rigid rows, each from its own pin, stretched by 10%, are paths of
// one forest, solved in lockstep (DistanceProjector::kLanes at a time): each is met in one
// sweep, as if it were alone, however their lengths differ.
TEST(DistanceProjector, PathsOfDifferentLengthsInOneForestAreEachMetInOneSweep) {
  std::vector<int> firstOf;
  std::vector<DistanceRow> rows;
  int particles = 0;
  for (int m = 1; m <= 9; ++m) {
    firstOf.push_back(particles);
    for (int k = 0; k < m; ++k)
      rows.push_back({particles + k, particles + k + 1, 1.0, 0, 0, false});
    particles += m + 1;
  }
  Eigen::VectorXd w = Eigen::VectorXd::Ones(particles);
  for (int first : firstOf) w[first] = 0;
  DistanceProjector p;
  p.build(rows, w);
  ASSERT_EQ(p.forests(), 1);
  ASSERT_EQ(p.paths(), 9);
  ASSERT_GT(p.paths(), DistanceProjector::kLanes);
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, particles);
  for (std::size_t c = 0; c < firstOf.size(); ++c)
    for (int k = 0; k <= static_cast<int>(c) + 1; ++k) {
      x(0, firstOf[c] + k) = 1.1 * k;
      x(1, firstOf[c] + k) = static_cast<double>(c);
    }
  const Eigen::Matrix3Xd x0 = x;
  substep(p, x, x0, 0.01);
  for (const DistanceRow& r : rows)
    EXPECT_NEAR((x.col(r.j) - x.col(r.i)).norm(), 1.0, 1e-12) << "row " << r.i << "-" << r.j;
  for (int first : firstOf) EXPECT_EQ(x(0, first), 0.0);
}

// A straight line between two pins, and two rows between one particle and a pin, would make a
// path's J W Jᵀ singular: no path joins the pinned particles twice, and a sweep of such rows
// stays finite.
TEST(DistanceProjector, NoPathReachesThePinsTwice) {
  const int m = 10;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(m + 1);
  w[0] = w[m] = 0;
  std::vector<DistanceRow> rows;
  for (int k = 0; k < m; ++k) rows.push_back({k, k + 1, 1.0, 0.0, 0.0, true});
  rows.push_back({1, 0, 1.0, 0.0, 0.0, true});  // a tether beside the first row
  DistanceProjector p;
  p.build(rows, w);
  for (int q = 0; q < p.paths(); ++q) {
    int pinned = 0;
    for (int k = p.pathStart(q); k < p.pathStart(q + 1); ++k)
      pinned += (w[p.row(k).i] == 0) + (w[p.row(k).j] == 0);
    EXPECT_LE(pinned, 1) << "path " << q;
  }
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, m + 1);
  for (int k = 0; k <= m; ++k) x(0, k) = 1.1 * k;  // taut: 11 between pins 11 apart
  const Eigen::Matrix3Xd x0 = x;
  substep(p, x, x0, 0.01);
  EXPECT_TRUE(x.allFinite());
}

// A rigid row between two free particles of masses 1 and 3 is met in one sweep, each end moved
// in proportion to its inverse mass, the centre of mass kept.
TEST(DistanceProjector, ARigidRowIsMetInOneSweepKeepingTheCentreOfMass) {
  Eigen::VectorXd w(2);
  w << 1.0, 1.0 / 3;
  DistanceProjector p;
  p.build({{0, 1, 1.0, 0.0, 0.0, false}}, w);
  Eigen::Matrix3Xd x = pairAt(2);
  const Eigen::Matrix3Xd x0 = x;
  const Eigen::Vector3d centre = (x.col(0) * 1 + x.col(1) * 3) / 4;
  substep(p, x, x0, 0.01);
  EXPECT_NEAR((x.col(1) - x.col(0)).norm(), 1.0, 1e-15);
  EXPECT_NEAR(((x.col(0) * 1 + x.col(1) * 3) / 4 - centre).norm(), 0.0, 1e-15);
  EXPECT_NEAR(x(0, 0), 0.75, 1e-15);  // the light end moves three times as far
}

// An elastic row of compliance α = 1/k moves its ends by h² k C w / (1 + h² k (w_i + w_j))
// (XPBD's Δλ with λ = 0): the implicit spring's position change, not all the way.
TEST(DistanceProjector, AnElasticRowMovesAsTheImplicitSpring) {
  Eigen::VectorXd w(2);
  w << 0.0, 2.0;  // particle 0 pinned
  const double k = 50, h = 0.01, stretch = 0.1;
  DistanceProjector p;
  p.build({{0, 1, 1.0, 1.0 / k, 0.0, false}}, w);
  Eigen::Matrix3Xd x = pairAt(1 + stretch);
  const Eigen::Matrix3Xd x0 = x;
  substep(p, x, x0, h);
  const double expected = h * h * k * stretch * 2.0 / (1 + h * h * k * 2.0);
  EXPECT_NEAR(1 + stretch - x(0, 1), expected, 1e-15);
}

// A unilateral row leaves a row within its length alone, and shortens one beyond it.
TEST(DistanceProjector, AUnilateralRowOnlyPulls) {
  Eigen::VectorXd w = Eigen::VectorXd::Ones(2);
  DistanceProjector p;
  p.build({{0, 1, 1.0, 0.0, 0.0, true}}, w);
  Eigen::Matrix3Xd x = pairAt(0.5);
  const Eigen::Matrix3Xd x0 = x;
  substep(p, x, x0, 0.01);
  EXPECT_EQ(x(0, 1), 0.5);
  x(0, 1) = 1.5;
  substep(p, x, x0, 0.01);
  EXPECT_NEAR(x(0, 1) - x(0, 0), 1.0, 1e-15);
}

// A rigid row starts its next substep from the given share of its multiplier, scaled by the square
// of the substeps' ratio (λ ~ F h²), applied to the positions; an elastic row starts from 0. A
// unilateral row then lets go of what it no longer needs: a row met exactly before the next
// substep is shortened by the carried share of its last correction, and the sweep puts it
// back at its length.
TEST(DistanceProjector, ARigidRowCarriesItsShareOfTheMultiplierIntoTheNextSubstep) {
  Eigen::VectorXd w(2);
  w << 0.0, 1.0;  // particle 0 pinned
  const double beta = 0.75;
  for (const double ratio : {1.0, 0.5}) {
    DistanceProjector p;
    p.build({{0, 1, 1.0, 0.0, 0.0, true}}, w);
    Eigen::Matrix3Xd x = pairAt(1.5);
    const Eigen::Matrix3Xd x0 = x;
    substep(p, x, x0, 0.01);  // λ = -0.5
    EXPECT_NEAR(x(0, 1), 1.0, 1e-15);
    p.begin(0.01 * ratio, Points(x.data(), 3, 2), beta);
    EXPECT_NEAR(x(0, 1), 1.0 - beta * ratio * ratio * 0.5, 1e-15);
    p.sweep(Points(x.data(), 3, 2), ConstPoints(x0.data(), 3, 2));
    EXPECT_NEAR(x(0, 1), 1.0, 1e-15) << "the unilateral row pushes back what it carried";
  }
  DistanceProjector elastic;
  elastic.build({{0, 1, 1.0, 0.02, 0.0, false}}, w);
  Eigen::Matrix3Xd x = pairAt(1.5);
  const Eigen::Matrix3Xd x0 = x;
  substep(elastic, x, x0, 0.01);
  const Eigen::Matrix3Xd after = x;
  elastic.begin(0.01, Points(x.data(), 3, 2), beta);
  EXPECT_EQ((x - after).cwiseAbs().maxCoeff(), 0.0) << "an elastic row starts from 0";
}

// Rows whose both ends are pinned can move nothing and are left out.
TEST(DistanceProjector, LeavesOutRowsBetweenPinnedParticles) {
  Eigen::VectorXd w(3);
  w << 0, 0, 1;
  DistanceProjector p;
  p.build({{0, 1, 1, 0, 0, false}, {1, 2, 1, 0, 0, false}}, w);
  EXPECT_EQ(p.rows(), 1);
}

}  // namespace
}  // namespace a3
