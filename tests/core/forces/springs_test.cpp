// Springs: forces are the energy's negative gradient, conserve momentum, stay finite.

#include "forces/springs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "systems/cloth_system.h"

namespace a3 {
namespace {

Eigen::Matrix3Xd perturbedCloth(const ClothSystem& cloth, double amount, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  Eigen::Matrix3Xd x = positions(cloth.state());
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] += u(rng);
  return x;
}

Eigen::Matrix3Xd springForces(const Springs& springs, const Eigen::Matrix3Xd& x) {
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  const ConstPoints cx(x.data(), 3, x.cols());
  springs.addForces(cx, cx, 0.0, Points(f.data(), 3, f.cols()));
  return f;
}

TEST(Springs, ForceIsMinusTheEnergyGradient) {
  ClothParams p = ClothParams::classic();
  p.n = 5;
  const ClothSystem cloth(p);
  const Springs& springs = *cloth.find<Springs>();
  Eigen::Matrix3Xd x = perturbedCloth(cloth, 0.05, 7);
  const Eigen::Matrix3Xd f = springForces(springs, x);
  const double eps = 1e-6;
  double worst = 0.0;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double keep = x.data()[k];
    x.data()[k] = keep + eps;
    const double up = springs.potentialEnergy(ConstPoints(x.data(), 3, x.cols()), 0);
    x.data()[k] = keep - eps;
    const double down = springs.potentialEnergy(ConstPoints(x.data(), 3, x.cols()), 0);
    x.data()[k] = keep;
    // Central difference: error O(eps²) relative to the curvature, far below the tolerance.
    const double gradient = (up - down) / (2 * eps);
    worst = std::max(worst, std::abs(f.data()[k] + gradient));
  }
  EXPECT_LT(worst, 1e-6 * f.cwiseAbs().maxCoeff() + 1e-8);
}

TEST(Springs, InternalForcesSumToZeroForAFreeCloth) {
  ClothParams p = ClothParams::classic();
  p.n = 8;
  const ClothSystem cloth(p);
  const Eigen::Matrix3Xd x = perturbedCloth(cloth, 0.1, 11);
  const Eigen::Matrix3Xd f = springForces(*cloth.find<Springs>(), x);
  const Eigen::Vector3d total = f.rowwise().sum();
  EXPECT_LT(total.norm(), 1e-12 * f.cwiseAbs().sum());
  // Angular momentum too: each pair of forces acts along the line between its particles.
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    torque += Eigen::Vector3d(x.col(i)).cross(Eigen::Vector3d(f.col(i)));
  EXPECT_LT(torque.norm(), 1e-12 * f.cwiseAbs().sum());
}

TEST(Springs, HookesLawOnOneSpring) {
  Springs s;
  s.add(0, 1, 1.0, 10.0, SpringKind::kOther);
  Eigen::Matrix3Xd x(3, 2);
  x << 0, 1.5, 0, 0, 0, 0;
  const Eigen::Matrix3Xd f = springForces(s, x);
  // Stretched by 0.5: particle 0 is pulled towards particle 1 with k · 0.5 = 5.
  EXPECT_DOUBLE_EQ(f(0, 0), 5.0);
  EXPECT_DOUBLE_EQ(f(0, 1), -5.0);
  EXPECT_DOUBLE_EQ(s.potentialEnergy(ConstPoints(x.data(), 3, 2), 0), 0.5 * 10 * 0.25);
}

TEST(Springs, ZeroLengthSpringGivesAFiniteForce) {
  Springs s;
  s.add(0, 1, 0.5, 10.0, SpringKind::kOther);  // rest 0.5, both ends at one point
  s.add(2, 3, 0.0, 10.0, SpringKind::kOther);  // rest 0, both ends at one point
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 4);
  const Eigen::Matrix3Xd f = springForces(s, x);
  EXPECT_TRUE(f.allFinite());
  EXPECT_TRUE(std::isfinite(s.potentialEnergy(ConstPoints(x.data(), 3, 4), 0)));
  // Nearly coincident: the force magnitude stays k |(|d| - r)| <= k r.
  x(0, 1) = 1e-13;
  const Eigen::Matrix3Xd g = springForces(s, x);
  EXPECT_TRUE(g.allFinite());
  EXPECT_LE(g.col(0).norm(), 10.0 * 0.5 + 1e-12);
}

}  // namespace
}  // namespace a3
