// The cloth built on Baraff and Witkin's triangles: the scene's effects, stability of a stiff
// sheet under implicit Euler at a large step, and its hanging shape converging with the grid.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "a3/simulation.h"
#include "forces/springs.h"
#include "forces/triangle_bend.h"
#include "forces/triangle_stretch_shear.h"
#include "steppers/implicit_euler.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

ClothParams triangleCloth(int n, const ClothTriangleParams& t = {}) {
  ClothParams p;
  p.n = n;
  p.kStructural = p.kShear = p.kFlex = p.damping = 0;
  p.strainLimit.reset();
  p.triangles = t;
  return p;
}

// The largest strain along u or v of the cloth's triangles.
double largestStrain(const ClothSystem& c) {
  const TriangleStretchShear* t = c.find<TriangleStretchShear>();
  double worst = 0.0;
  const ConstPoints x = positions(c.state());
  for (int k = 0; k < t->size(); ++k) {
    const Eigen::Vector3d s = t->strains(x, k);
    worst = std::max({worst, s[0], s[1]});
  }
  return worst;
}

TEST(ClothModels, TheTrianglesAreEffectsOnlyWhenAsked) {
  const ClothSystem springs{ClothParams{}};
  EXPECT_EQ(springs.find<TriangleStretchShear>(), nullptr);
  EXPECT_EQ(springs.find<TriangleBend>(), nullptr);
  const ClothSystem triangles(triangleCloth(10));
  EXPECT_EQ(triangles.find<Springs>(), nullptr);
  ASSERT_NE(triangles.find<TriangleStretchShear>(), nullptr);
  EXPECT_EQ(triangles.find<TriangleStretchShear>()->size(), 2 * 9 * 9);
  ASSERT_NE(triangles.find<TriangleBend>(), nullptr);
  // Interior edges: 9 × 9 diagonals, 2 × 9 × 8 between cells.
  EXPECT_EQ(triangles.find<TriangleBend>()->size(), 81 + 144);
  ClothParams both = triangleCloth(10, {500, 50, 0, 0});
  both.kStructural = 8;
  const ClothSystem mixed(both);
  EXPECT_NE(mixed.find<Springs>(), nullptr);
  EXPECT_NE(mixed.find<TriangleStretchShear>(), nullptr);
  EXPECT_EQ(mixed.find<TriangleBend>(), nullptr);  // bend 0: not created
}

TEST(ClothModels, RefusesNegativeTriangleParametersNamingTheField) {
  for (const char* field : {"stretch", "shear", "bend", "damping"}) {
    ClothTriangleParams t;
    if (std::string(field) == "stretch") t.stretch = -1;
    if (std::string(field) == "shear") t.shear = -1;
    if (std::string(field) == "bend") t.bend = -1;
    if (std::string(field) == "damping") t.damping = -1;
    try {
      ClothSystem c(triangleCloth(5, t));
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(field) + ": found -1"), std::string::npos)
          << e.what();
    }
  }
}

// A stiff sheet (10,000 N/m: strain under its own weight below 1%) falling from horizontal
// under implicit Euler at h = 1/30: 20 s without divergence, the energy never above the start.
TEST(ClothModels, StiffStretchIsStableUnderImplicitEulerAtLargeSteps) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "600 implicit steps of a stiff cloth: optimized, unsanitized builds";
#endif
  const double h = 1.0 / 30.0;
  Simulation sim(std::make_unique<ClothSystem>(triangleCloth(15, {10000, 1000, 0.002, 0.01})),
                 std::make_unique<ImplicitEuler>(), h);
  const ClothSystem& cloth = static_cast<const ClothSystem&>(sim.system());
  const double start = cloth.energy(cloth.state(), cloth.time());
  for (int k = 0; k < 600; ++k) {
    ASSERT_EQ(sim.advance(1), 1) << "step " << k;
    ASSERT_FALSE(cloth.findDivergence(cloth.state())) << "step " << k;
    ASSERT_LE(cloth.energy(cloth.state(), cloth.time()), start + 1e-9) << "step " << k;
  }
  EXPECT_LT(largestStrain(cloth), 0.01);
  // It has fallen and hangs: its centre is far below the pins.
  EXPECT_LT(positions(cloth.state())(1, cloth.indexOf(7, 7)), 0.5);
}

// The strain energy of the flat n x n sheet under the uniform map x -> o + F (x - o) of its
// rest positions (o the grid's corner), as springs over as triangles: withSpringsAsStiffAs'
// springs and the default triangles.
double springsOverTriangles(int n, const Eigen::Matrix3d& F) {
  const ClothParams triangles = triangleCloth(n);
  ClothParams springs;
  springs.n = n;
  springs = withSpringsAsStiffAs(springs, *triangles.triangles);
  ClothSystem t(triangles), s(springs);
  State X = t.state();
  Points x = positions(X);
  for (int k = 0; k < x.cols(); ++k)
    x.col(k) = triangles.origin + F * (x.col(k) - triangles.origin);
  const ConstPoints deformed(x.data(), 3, x.cols());
  return s.find<Springs>()->potentialEnergy(deformed, 0) /
         t.find<TriangleStretchShear>()->potentialEnergy(deformed, 0);
}

// Springs as stiff as the triangles store the triangles' energy under a uniaxial strain (along
// either side of the sheet) and a simple shear, but for the lattice's edges: along a side the
// springs store (k_s n (n - 1) + k_d (n - 1)^2 + 4 k_f n (n - 2)) / (stretch (n - 1)^2) times the
// triangles' energy (row and flex spring counts against the cells), 1 + 0.45 / (n - 1) + O(n^-2)
// for the default sheet. So the ratio tends to 1 as 1 / n: the limit extrapolated from n = 17
// and 33 is within 1e-3 of 1 (a spring kind 1% off would move it by about 0.5%), and the shear
// (only the diagonals, 2 (n - 1)^2 of them for the (n - 1)^2 cells) matches at every n.
TEST(ClothModels, SpringsAsStiffAsTheTrianglesStoreTheirStrainEnergy) {
  constexpr double kStrain = 1e-4;
  for (const int axis : {0, 2}) {  // the horizontal sheet's sides: along x and along z
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    F(axis, axis) += kStrain;
    double excess[3];
    const int grids[3] = {9, 17, 33};
    for (int k = 0; k < 3; ++k) {
      const double n = grids[k];
      const double closedForm =
          (450 * n * (n - 1) + 100 * (n - 1) * (n - 1) + 4 * 112.5 * n * (n - 2)) /
          (1000 * (n - 1) * (n - 1));
      const double ratio = springsOverTriangles(grids[k], F);
      EXPECT_NEAR(ratio, closedForm, 1e-3) << "axis " << axis << ", n = " << n;
      excess[k] = ratio - 1;
    }
    EXPECT_GT(excess[0], excess[1]);
    EXPECT_GT(excess[1], excess[2]);
    EXPECT_GT(excess[2], 0);
    EXPECT_NEAR(2 * (1 + excess[2]) - (1 + excess[1]), 1.0, 1e-3) << "axis " << axis;
  }
  Eigen::Matrix3d shear = Eigen::Matrix3d::Identity();
  shear(0, 2) = kStrain;  // x += gamma z
  for (const int n : {9, 33}) EXPECT_NEAR(springsOverTriangles(n, shear), 1.0, 1e-3) << n;
}

// Pinned along 0.25 of row 0 at each corner (systems/cloth_system.h: clips of a fixed size).
ClothParams clipped(const ClothParams& p) { return clippedAtCorners(p, 0.25); }

TEST(ClothModels, ClipsPinRowZeroWithinTheirLengthOfEachCorner) {
  using Pins = std::vector<std::array<int, 2>>;
  ClothParams p;
  p.n = 9;  // spacing 0.25
  EXPECT_EQ(clipped(p).effectivePins(), (Pins{{0, 0}, {0, 1}, {0, 7}, {0, 8}}));
  p.n = 17;  // spacing 0.125
  EXPECT_EQ(clipped(p).effectivePins(), (Pins{{0, 0}, {0, 1}, {0, 2}, {0, 14}, {0, 15}, {0, 16}}));
  EXPECT_EQ(clippedAtCorners(p, 0).effectivePins(), (Pins{{0, 0}, {0, 16}}));
}

// The centre particle's sag below the pins after the cloth has come to rest (implicit Euler at
// h = 1/30 with the multigrid preconditioner, 6 s: the sag is then within 1e-6 of its value
// after 12 s at n = 65), and the triangles' mean strain along u and v then (0 without
// triangles).
struct Rest {
  double sag, meanStrain;
};
Rest atRest(const ClothParams& p) {
  auto stepper = std::make_unique<ImplicitEuler>();
  stepper->setPreconditioner(Preconditioner::kMultigrid);
  Simulation sim(std::make_unique<ClothSystem>(p), std::move(stepper), 1.0 / 30.0);
  sim.advance(180);
  const ClothSystem& cloth = static_cast<const ClothSystem&>(sim.system());
  const ConstPoints x = positions(cloth.state());
  double mean = 0.0;
  if (const TriangleStretchShear* t = cloth.find<TriangleStretchShear>()) {
    for (int k = 0; k < t->size(); ++k) mean += t->strains(x, k).head<2>().sum();
    mean /= 2 * t->size();
  }
  return {p.origin.y() - x(1, cloth.indexOf(p.n / 2, p.n / 2)), mean};
}

// The same sheet at n = 9, 17, 33, 65 (spacings 1/4 to 1/32): the triangle model's parameters
// are physical, so the mean strain is the same at every n and the resting sag converges. Linear
// elements converge linearly or better on a smooth problem (each difference half the one
// before); the ends of the clips concentrate the strain as r^(-1/2), which slows the rate on
// coarse grids, and it approaches linear as the grid is refined: measured, the sag is 1.01379,
// 1.01554, 1.01660, 1.01720 below the pins, each difference 0.60 and then 0.57 times the one
// before. The spring cloth's sag (with its strain limit) moves further at each refinement
// instead.
TEST(ClothModels, HangingShapeConvergesWithTheGridForTrianglesNotForSprings) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "eight cloths up to 65 x 65 brought to rest: optimized, unsanitized builds";
#endif
  constexpr int kGrids = 4;
  Rest tri[kGrids];
  double spr[kGrids];
  for (int k = 0; k < kGrids; ++k) {
    const int n = (8 << k) + 1;
    tri[k] = atRest(clipped(triangleCloth(n)));
    ClothParams springs;
    springs.n = n;
    spr[k] = atRest(clipped(springs)).sag;
  }
  const auto sags = [](const auto& v, auto sag) {
    std::string s;
    for (const auto& r : v) s += " " + std::to_string(sag(r));
    return s;
  };
  const std::string triSags = sags(tri, [](const Rest& r) { return r.sag; });
  double ratio[kGrids - 2];
  for (int k = 0; k + 2 < kGrids; ++k)
    ratio[k] = std::abs(tri[k + 2].sag - tri[k + 1].sag) / std::abs(tri[k + 1].sag - tri[k].sag);
  // Converging, faster on finer grids, and within a fifth of linear on the finest.
  EXPECT_LE(ratio[0], 0.65) << triSags;
  EXPECT_LT(ratio[1], ratio[0]) << triSags;
  EXPECT_LE(ratio[1], 0.6) << triSags;
  EXPECT_GT(tri[0].meanStrain, 1e-4);
  for (int k = 1; k < kGrids; ++k)
    EXPECT_NEAR(tri[k].meanStrain, tri[0].meanStrain, 0.05 * tri[0].meanStrain)
        << "n = " << (8 << k) + 1;
  const std::string springSags = sags(spr, [](double s) { return s; });
  for (int k = 0; k + 2 < kGrids; ++k)
    EXPECT_GT(std::abs(spr[k + 2] - spr[k + 1]), std::abs(spr[k + 1] - spr[k])) << springSags;
}

}  // namespace
}  // namespace a3
