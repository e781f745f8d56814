// Force Jacobians of the effects against central differences of their forces, and the
// semidefiniteness that implicit Euler's conjugate gradients rely on.

#include "a3/force_jacobian.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <utility>
#include <vector>

#include "effect_derivatives.h"
#include "forces/springs.h"
#include "forces/viscous_drag.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

using test::dense;
using test::jacobianOf;
using test::numericJacobian;

TEST(ForceJacobian, StretchedSpringsMatchCentralDifferences) {
  Eigen::Matrix3Xd x(3, 4), v = Eigen::Matrix3Xd::Zero(3, 4);
  x << 0, 1.3, 0.2, 1.1,  //
      0, 0.1, 1.4, 1.2,   //
      0, -0.2, 0.3, 0.1;
  Springs s;
  s.add(0, 1, 1.0, 40, SpringKind::kStructural);
  s.add(0, 2, 1.0, 20, SpringKind::kShear);
  s.add(1, 3, 0.5, 10, SpringKind::kFlex);
  s.add(2, 3, 0.0, 5, SpringKind::kOther);  // zero rest length: linear
  const ForceJacobian J = jacobianOf(s, x, v);
  EXPECT_LT((dense(J, true) - numericJacobian(s, x, v, true)).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_EQ(dense(J, false).cwiseAbs().maxCoeff(), 0.0);
  // Newton's third law: every column of ∂F/∂x sums to zero over the particles.
  const Eigen::MatrixXd D = dense(J, true);
  for (int r = 0; r < 3; ++r) {
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(12);
    for (int i = 0; i < 4; ++i) sum += D.row(3 * i + r);
    EXPECT_LT(sum.cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ForceJacobian, CompressedSpringsKeepMinusDxPositiveSemidefinite) {
  Eigen::Matrix3Xd x(3, 3), v = Eigen::Matrix3Xd::Zero(3, 3);
  x << 0, 0.3, 0.1,  //
      0, 0.1, 0.4,   //
      0, 0.0, -0.1;
  Springs s;  // all three at a fraction of their rest lengths
  s.add(0, 1, 1.0, 40, SpringKind::kStructural);
  s.add(1, 2, 1.0, 40, SpringKind::kStructural);
  s.add(0, 2, 1.0, 40, SpringKind::kStructural);
  const Eigen::MatrixXd K = -dense(jacobianOf(s, x, v), true);
  EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues();
  EXPECT_GT(eig.minCoeff(), -1e-9);
  // Along each spring the clamped Jacobian is still exact: u ᵀ (∂F_0/∂x_0) u = -k.
  const Eigen::Vector3d u = (x.col(0) - x.col(1)).normalized();
  Springs one;
  one.add(0, 1, 1.0, 40, SpringKind::kStructural);
  const Eigen::MatrixXd K1 = dense(jacobianOf(one, x.leftCols(2), v.leftCols(2)), true);
  EXPECT_NEAR(u.dot(K1.block<3, 3>(0, 0) * u), -40.0, 1e-9);
}

TEST(ForceJacobian, ZeroLengthSpringIsFiniteAndDragIsMinusKIdentity) {
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 2), v = Eigen::Matrix3Xd::Ones(3, 2);
  Springs s;
  s.add(0, 1, 0.5, 40, SpringKind::kStructural);
  const Eigen::MatrixXd K = dense(jacobianOf(s, x, v), true);
  EXPECT_TRUE(K.allFinite());
  ViscousDrag drag(0.3);
  const ForceJacobian J = jacobianOf(drag, x, v);
  EXPECT_LT((dense(J, false) + 0.3 * Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-15);
  EXPECT_LT((dense(J, false) - numericJacobian(drag, x, v, false)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ForceJacobian, ABlockOutsideThePatternIsAnError) {
  ForceJacobian J;
  J.beginPattern(3);
  J.addDx(0, 1, Eigen::Matrix3d::Zero());
  J.endPattern();
  EXPECT_EQ(J.find(1, 0), -1);
  EXPECT_GE(J.find(0, 1), 0);
  EXPECT_GE(J.find(2, 2), 0);  // diagonal blocks always exist
  EXPECT_THROW(J.addDx(1, 0, Eigen::Matrix3d::Identity()), std::logic_error);
}

// ∂F/∂v is kept only where an effect recorded one (drag: the diagonal); elsewhere it is zero,
// and adding a velocity part that was not recorded is an error like any block outside the
// pattern.
TEST(ForceJacobian, VelocityPartOnlyWhereRecorded) {
  ForceJacobian J;
  J.beginPattern(2);
  J.addPairDx(0, 1, Eigen::Matrix3d::Zero());
  J.addDv(1, 1, Eigen::Matrix3d::Zero());
  J.endPattern();
  const int k11 = J.find(1, 1), k01 = J.find(0, 1), k00 = J.find(0, 0);
  EXPECT_TRUE(J.hasDv(k11));
  EXPECT_FALSE(J.hasDv(k01));
  EXPECT_FALSE(J.hasDv(k00));
  J.addDv(1, 1, 2.0 * Eigen::Matrix3d::Identity());
  J.addPairDx(0, 1, Eigen::Matrix3d::Identity());
  EXPECT_EQ(J.dv(k11), 2.0 * Eigen::Matrix3d::Identity());
  EXPECT_EQ(J.dv(k01), Eigen::Matrix3d::Zero());
  EXPECT_EQ(J.dx(k00), Eigen::Matrix3d::Identity());
  EXPECT_EQ(J.dx(k01), -Eigen::Matrix3d::Identity());
  EXPECT_EQ(J.dx(J.find(1, 0)), -Eigen::Matrix3d::Identity());
  EXPECT_THROW(J.addDv(0, 1, Eigen::Matrix3d::Identity()), std::logic_error);
  J.setZero();
  EXPECT_EQ(J.dv(k11), Eigen::Matrix3d::Zero());
  EXPECT_EQ(J.dx(k01), Eigen::Matrix3d::Zero());
}

// addSymmetric writes a block and its mirror (the transpose) with one look-up, and the velocity
// parts only when given.
TEST(ForceJacobian, SymmetricPairsWriteBothBlocks) {
  ForceJacobian J;
  J.beginPattern(3);
  J.addSymmetric(0, 2, Eigen::Matrix3d::Zero());
  const Eigen::Matrix3d zero = Eigen::Matrix3d::Zero();
  J.addSymmetric(1, 2, zero, &zero);
  J.addSymmetric(1, 1, zero, &zero);
  J.endPattern();
  EXPECT_EQ(J.find(0, 1), -1);
  Eigen::Matrix3d K;
  K << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  J.addSymmetric(0, 2, K);
  J.addSymmetric(1, 2, K, &K);
  J.addSymmetric(1, 1, K, &K);
  EXPECT_EQ(J.dx(J.find(0, 2)), K);
  EXPECT_EQ(J.dx(J.find(2, 0)), K.transpose());
  EXPECT_FALSE(J.hasDv(J.find(0, 2)));
  EXPECT_EQ(J.dv(J.find(1, 2)), K);
  EXPECT_EQ(J.dv(J.find(2, 1)), K.transpose());
  EXPECT_EQ(J.dx(J.find(1, 1)), K);  // a diagonal block once, not with its transpose
  EXPECT_EQ(J.dv(J.find(1, 1)), K);
  EXPECT_THROW(J.addSymmetric(0, 2, K, &K), std::logic_error);
  EXPECT_THROW(J.addSymmetric(0, 1, K), std::logic_error);
}

// A 6 x 6 spring cloth (dampers, drag) and a 6 x 6 triangle cloth (damped stretch, shear and
// bend).
std::vector<ClothParams> smallClothModels() {
  ClothParams springs;
  springs.n = 6;
  ClothParams triangles = withTriangles(ClothParams{});
  triangles.n = 6;
  return {springs, triangles};
}

// The cloth's positions moved by up to 5 cm and velocities of up to 0.5 m/s, at random.
std::pair<Eigen::Matrix3Xd, Eigen::Matrix3Xd> awayFromRestAndMoving(const ClothSystem& cloth,
                                                                    unsigned seed) {
  const int n = cloth.particleCount();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  Eigen::Matrix3Xd x = positions(cloth.state()), v(3, n);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      x(a, i) += u(rng);
      v(a, i) = 10 * u(rng);
    }
  return {x, v};
}

// The combined form keeps, above the diagonal, α ∂F/∂x + β ∂F/∂v of the separate form, and
// (∂F/∂x) v: for a spring cloth with dampers and drag and for a triangle cloth with damped
// stretch, shear and bend, each away from rest and moving.
TEST(ForceJacobian, TheCombinedFormIsTheSeparateFormsCombination) {
  for (const ClothParams& params : smallClothModels()) {
    ClothSystem cloth(params);
    const int n = cloth.particleCount();
    const auto [x, v] = awayFromRestAndMoving(cloth, 3);
    const ConstPoints cx(x.data(), 3, n), cv(v.data(), 3, n);
    ForceJacobian separate, combined;
    separate.beginPattern(n);
    combined.beginPattern(n, JacobianForm::kCombined);
    for (ForceJacobian* J : {&separate, &combined}) {
      cloth.addForceJacobians(cx, cv, 0.0, *J);
      J->endPattern();
    }
    EXPECT_THROW(cloth.addForceJacobians(cx, cv, 0.0, combined), std::logic_error)
        << "filled before setCombination";
    const double alpha = -0.01 * 0.01, beta = -0.01;
    combined.setCombination(alpha, beta, cv);
    for (ForceJacobian* J : {&separate, &combined}) {
      J->setZero();
      cloth.addForceJacobians(cx, cv, 0.0, *J);
    }
    ASSERT_EQ(combined.blockCount(), separate.blockCount());
    double worst = 0.0, scale = 0.0;
    Eigen::Matrix3Xd product = Eigen::Matrix3Xd::Zero(3, n);
    for (int i = 0; i < n; ++i)
      for (int k = separate.rowBegin(i); k < separate.rowEnd(i); ++k) {
        const int j = separate.column(k);
        ASSERT_EQ(combined.column(k), j);
        product.col(i) += separate.dx(k) * v.col(j);
        if (j < i) continue;
        const Eigen::Matrix3d expected = alpha * separate.dx(k) + beta * separate.dv(k);
        worst = std::max(worst, (combined.sum(k) - expected).cwiseAbs().maxCoeff());
        scale = std::max(scale, expected.cwiseAbs().maxCoeff());
      }
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(worst, 1e-13 * scale);
    EXPECT_LT((combined.dxTimesV() - product).cwiseAbs().maxCoeff(),
              1e-12 * product.cwiseAbs().maxCoeff());
  }
}

// MechanicalSystem::forcesAndJacobians, the effects that do not split giving both in one pass
// (the triangles: one frame and one angle each), against forces() and addForceJacobians():
// the same forces bit for bit, the same Jacobians up to the order of their sums.
TEST(ForceJacobian, OnePassGivesTheForcesAndJacobiansOfTwo) {
  for (const ClothParams& params : smallClothModels()) {
    ClothSystem cloth(params);
    const int n = cloth.particleCount();
    const auto [x, v] = awayFromRestAndMoving(cloth, 5);
    const ConstPoints cx(x.data(), 3, n), cv(v.data(), 3, n);
    ForceJacobian apart, together;
    for (ForceJacobian* J : {&apart, &together}) {
      J->beginPattern(n, JacobianForm::kCombined);
      cloth.addForceJacobians(cx, cv, 0.0, *J);
      J->endPattern();
      J->setCombination(-1e-4, -1e-2, cv);
      J->setZero();
    }
    Eigen::Matrix3Xd f1(3, n), f2(3, n);
    cloth.forces(cx, cv, 0.0, Points(f1.data(), 3, n));
    cloth.addForceJacobians(cx, cv, 0.0, apart);
    cloth.forcesAndJacobians(cx, cv, 0.0, Points(f2.data(), 3, n), together);
    EXPECT_EQ((f1.array() != f2.array()).count(), 0);
    double worst = 0.0, scale = 0.0;
    for (int i = 0; i < n; ++i)
      for (int k = apart.rowBegin(i); k < apart.rowEnd(i); ++k)
        if (apart.column(k) >= i) {
          worst = std::max(worst, (apart.sum(k) - together.sum(k)).cwiseAbs().maxCoeff());
          scale = std::max(scale, apart.sum(k).cwiseAbs().maxCoeff());
        }
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(worst, 1e-13 * scale);
    EXPECT_LT((apart.dxTimesV() - together.dxTimesV()).cwiseAbs().maxCoeff(),
              1e-12 * apart.dxTimesV().cwiseAbs().maxCoeff());
  }
}

// The effects whose Jacobians split by rows (springs with dampers, drag, gravity) give, over
// any cut of the rows into ranges, each its own range's parts, the blocks and (∂F/∂x) v one
// pass over every particle gives, bit for bit: on a 9 x 9 cloth away from rest and moving,
// whose springs (the flex ones reach 18 particles on) cross every boundary of the cuts.
TEST(ForceJacobian, RowRangesGiveTheBitsOfOnePass) {
  ClothParams params;
  params.n = 9;
  ClothSystem cloth(params);
  const int n = cloth.particleCount();
  const auto [x, v] = awayFromRestAndMoving(cloth, 7);
  const ConstPoints cx(x.data(), 3, n), cv(v.data(), 3, n);
  int splitting = 0;
  for (const auto& effect : cloth.effects()) splitting += effect->splitsJacobiansByParticle();
  ASSERT_EQ(splitting, 3) << "springs, drag and gravity";
  // Cuts: one range; halves; ranges of 1, 2, 9 (a row), 10, 18 and 41; an empty one first.
  const std::vector<std::vector<int>> cuts = {
      {0, n}, {0, n / 2, n}, {0, 1, 3, 12, 22, 40, n}, {0, 0, 40, 41, n}};
  auto fill = [&](const std::vector<int>& cut, ForceJacobian& J) {
    J.beginPattern(n, JacobianForm::kCombined);
    cloth.addForceJacobians(cx, cv, 0.0, J);
    J.endPattern();
    J.setCombination(-1e-4, -1e-2, cv);
    J.setZero();
    for (std::size_t r = 0; r + 1 < cut.size(); ++r)
      for (const auto& effect : cloth.effects())
        if (effect->splitsJacobiansByParticle())
          effect->addRangeJacobians(cx, cv, 0.0, J, cut[r], cut[r + 1]);
  };
  ForceJacobian whole;
  whole.beginPattern(n, JacobianForm::kCombined);
  cloth.addForceJacobians(cx, cv, 0.0, whole);
  whole.endPattern();
  whole.setCombination(-1e-4, -1e-2, cv);
  whole.setZero();
  for (const auto& effect : cloth.effects())
    if (effect->splitsJacobiansByParticle()) effect->addJacobians(cx, cv, 0.0, whole);
  for (const std::vector<int>& cut : cuts) {
    ForceJacobian J;
    fill(cut, J);
    int differ = 0, blocks = 0;
    for (int i = 0; i < n; ++i)
      for (int k = whole.rowBegin(i); k < whole.rowEnd(i); ++k)
        if (whole.column(k) >= i) {
          ++blocks;
          differ += (whole.sum(k).array() != J.sum(k).array()).any();
        }
    EXPECT_GT(blocks, n);
    EXPECT_EQ(differ, 0) << cut.size() - 1 << " ranges";
    EXPECT_EQ((whole.dxTimesV().array() != J.dxTimesV().array()).count(), 0)
        << cut.size() - 1 << " ranges";
    EXPECT_GT(J.dxTimesV().cwiseAbs().maxCoeff(), 0.0);
  }
}

// Below the diagonal, a block addDx adds enters the product (∂F/∂x) v but not the sums: its
// transpose above the diagonal stands for it.
TEST(ForceJacobian, TheCombinedFormTakesTheUpperHalf) {
  ForceJacobian J;
  J.beginPattern(2, JacobianForm::kCombined);
  J.addDx(0, 1, Eigen::Matrix3d::Zero());
  J.addDx(1, 0, Eigen::Matrix3d::Zero());
  J.addDv(0, 0, Eigen::Matrix3d::Zero());
  J.endPattern();
  Eigen::Matrix3Xd v(3, 2);
  v << 1, 4, 2, 5, 3, 6;
  EXPECT_THROW(J.setCombination(1.0, 1.0, ConstPoints(v.data(), 3, 1)), std::invalid_argument);
  J.setCombination(2.0, 3.0, ConstPoints(v.data(), 3, 2));
  J.setZero();
  Eigen::Matrix3d K;
  K << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  J.addDx(0, 1, K);
  J.addDx(1, 0, K.transpose());
  J.addDv(0, 0, Eigen::Matrix3d::Identity());
  EXPECT_EQ(J.sum(J.find(0, 1)), 2.0 * K);
  EXPECT_EQ(J.sum(J.find(0, 0)), 3.0 * Eigen::Matrix3d::Identity());
  EXPECT_EQ(J.dxTimesV().col(0), K * v.col(1));
  EXPECT_EQ(J.dxTimesV().col(1), K.transpose() * v.col(0));
  EXPECT_THROW(J.addDv(0, 1, K), std::logic_error);  // no velocity part recorded there
}

}  // namespace
}  // namespace a3
