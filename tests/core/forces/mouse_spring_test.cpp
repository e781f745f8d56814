// The mouse-drag spring: Hooke's law toward the target, its energy, and its life as an effect.

#include "forces/mouse_spring.h"

#include <gtest/gtest.h>

#include "systems/cloth_system.h"

namespace a3 {
namespace {

TEST(MouseSpring, PullsTowardTheTargetWithHookesLaw) {
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 3);
  x.col(1) = Eigen::Vector3d(1, 2, 3);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 3);
  const MouseSpring spring(1, Eigen::Vector3d(1, 0, 1), 5.0);
  const ConstPoints cx(x.data(), 3, 3);
  spring.addForces(cx, cx, 0.0, Points(f.data(), 3, 3));
  // F = -k (x - target) = -5 (0, 2, 2); other particles feel nothing.
  EXPECT_EQ(f.col(1), Eigen::Vector3d(0, -10, -10));
  EXPECT_EQ(f.col(0), Eigen::Vector3d::Zero());
  EXPECT_EQ(f.col(2), Eigen::Vector3d::Zero());
  // U = ½ k |x - target|² = ½ · 5 · 8
  EXPECT_DOUBLE_EQ(spring.potentialEnergy(cx, 0.0), 20.0);
}

TEST(MouseSpring, ForceIsMinusTheEnergyGradient) {
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 2);
  x.col(0) = Eigen::Vector3d(0.3, -0.7, 1.1);
  const MouseSpring spring(0, Eigen::Vector3d(-0.2, 0.4, 0.9), 3.0);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 2);
  spring.addForces(ConstPoints(x.data(), 3, 2), ConstPoints(x.data(), 3, 2), 0.0,
                   Points(f.data(), 3, 2));
  const double eps = 1e-6;
  for (int d = 0; d < 3; ++d) {
    Eigen::Matrix3Xd xp = x, xm = x;
    xp(d, 0) += eps;
    xm(d, 0) -= eps;
    const double g = (spring.potentialEnergy(ConstPoints(xp.data(), 3, 2), 0) -
                      spring.potentialEnergy(ConstPoints(xm.data(), 3, 2), 0)) /
                     (2 * eps);
    EXPECT_NEAR(f(d, 0), -g, 1e-8);
  }
}

TEST(MouseSpring, ExistsOnlyWhileDragging) {
  ClothParams p = ClothParams::classic();
  p.n = 4;
  ClothSystem cloth(p);
  const unsigned before = cloth.structureVersion();
  const std::size_t effects = cloth.effects().size();
  const int grabbed = cloth.indexOf(3, 3);
  const Eigen::Vector3d target = cloth.initialPosition(grabbed) + Eigen::Vector3d(0, 0.5, 0);
  MouseSpring& spring = cloth.addEffect(std::make_unique<MouseSpring>(grabbed, target, 10.0));
  EXPECT_NE(cloth.structureVersion(), before);
  // Energy grows by exactly ½ k |x - target|² = ½ · 10 · 0.25.
  State X = cloth.state();
  const double withSpring = cloth.energy(X, 0.0);
  spring.setTarget(cloth.initialPosition(grabbed));
  EXPECT_NEAR(withSpring - cloth.energy(X, 0.0), 1.25, 1e-12);
  EXPECT_TRUE(cloth.removeEffect(&spring));
  EXPECT_EQ(cloth.effects().size(), effects);
}

}  // namespace
}  // namespace a3
