// Per-vertex normals of the cloth's mesh: flat → the plane's normal, bent → the surface's normal.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "systems/cloth_system.h"

namespace a3 {
namespace {

/// The cloth's geometry with its particles moved to x (velocities zero).
Geometry clothAt(const ClothSystem& cloth, const Eigen::Matrix3Xd& x) {
  State X = State::Zero(6 * x.cols());
  positions(X) = x;
  Geometry g;
  cloth.geometry(X, g);
  return g;
}

TEST(VertexNormals, FlatClothHasThePlanesNormalEverywhere) {
  const ClothSystem cloth;  // starts flat in the x–z plane
  Geometry g;
  cloth.geometry(cloth.state(), g);
  ASSERT_EQ(g.normals.cols(), cloth.particleCount());
  // Every triangle is wound the same way, so every vertex gets the same one of ±y.
  const double sign = g.normals(1, 0);
  ASSERT_EQ(std::abs(sign), 1.0);
  for (Eigen::Index i = 0; i < g.normals.cols(); ++i)
    EXPECT_LT((g.normals.col(i) - sign * Eigen::Vector3d::UnitY()).norm(), 1e-12) << i;
}

TEST(VertexNormals, RotatedFlatClothHasTheRotatedNormal) {
  const ClothSystem cloth;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  const Eigen::Matrix3Xd x = R * positions(cloth.state());
  Geometry flat, turned;
  cloth.geometry(cloth.state(), flat);
  turned = clothAt(cloth, x);
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    EXPECT_LT((turned.normals.col(i) - R * flat.normals.col(i)).norm(), 1e-12) << i;
}

TEST(VertexNormals, ClothOnACylinderHasRadialNormals) {
  ClothParams p = ClothParams::classic();
  p.n = 15;
  const ClothSystem cloth(p);
  // Wrap the grid onto a cylinder of radius r about the z axis: column j at angle φ_j, row i at
  // height z_i. Each interior vertex's fan of six triangles is symmetric under the half-turn
  // about the radius through it (it maps the (i, j)–(i+1, j+1) diagonals onto each other), so
  // the area-weighted sum lies exactly along that radius: radial up to round-off.
  const double r = 0.8;
  Eigen::Matrix3Xd x(3, cloth.particleCount());
  for (int i = 0; i < p.n; ++i)
    for (int j = 0; j < p.n; ++j) {
      const double phi = -1.2 + 2.4 * j / (p.n - 1);
      x.col(cloth.indexOf(i, j)) = Eigen::Vector3d(r * std::sin(phi), r * std::cos(phi), 0.1 * i);
    }
  const Geometry g = clothAt(cloth, x);
  double sign = 0.0;
  for (int i = 1; i + 1 < p.n; ++i)
    for (int j = 1; j + 1 < p.n; ++j) {
      const int k = cloth.indexOf(i, j);
      const Eigen::Vector3d radial = Eigen::Vector3d(x(0, k), x(1, k), 0).normalized();
      const double c = g.normals.col(k).dot(radial);
      if (sign == 0.0) sign = c > 0 ? 1.0 : -1.0;
      EXPECT_NEAR(c, sign, 1e-12) << "row " << i << " column " << j;
    }
  // Boundary vertices see a one-sided fan: still unit length and within the cylinder's bend
  // over one cell (2.4 / 14 rad) of the radius.
  const double cell = 2.4 / (p.n - 1);
  for (int j = 0; j < p.n; ++j) {
    const int k = cloth.indexOf(0, j);
    const Eigen::Vector3d radial = Eigen::Vector3d(x(0, k), x(1, k), 0).normalized();
    EXPECT_NEAR(g.normals.col(k).norm(), 1.0, 1e-12);
    EXPECT_GT(sign * g.normals.col(k).dot(radial), std::cos(cell)) << "column " << j;
  }
}

}  // namespace
}  // namespace a3
