// The upper-triangle block matrix that implicit Euler's conjugate gradients multiply by: its
// product against the dense symmetric matrix it stands for, and its refusal of patterns that
// are not symmetric.

#include "linalg/symmetric_block_matrix.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "a3/force_jacobian.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

// The pattern of a cloth's springs and drag (runs of every offset, short and long).
ForceJacobian clothPattern(int n) {
  ClothParams p = ClothParams::classic();
  p.n = n;
  ClothSystem cloth(p);
  ForceJacobian J;
  J.beginPattern(cloth.particleCount());
  cloth.addForceJacobians(positions(cloth.state()), velocities(cloth.state()), 0.0, J);
  J.endPattern();
  return J;
}

// The pattern of `pairs` random pairs among n particles: runs of one or two blocks, which the
// product takes row by row.
ForceJacobian scatteredPattern(int n, int pairs) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, n - 1);
  ForceJacobian J;
  J.beginPattern(n);
  for (int k = 0; k < pairs; ++k) {
    const int i = pick(rng), j = pick(rng);
    J.addDx(i, j, Eigen::Matrix3d::Zero());
    J.addDx(j, i, Eigen::Matrix3d::Zero());
  }
  J.endPattern();
  return J;
}

TEST(SymmetricBlockMatrix, ProductEqualsTheDenseSymmetricMatrix) {
  std::vector<ForceJacobian> patterns;
  for (int n : {2, 3, 7, 24}) patterns.push_back(clothPattern(n));  // 24: runs over a chunk
  patterns.push_back(scatteredPattern(300, 1500));
  for (const ForceJacobian& J : patterns) {
    SymmetricBlockMatrix A;
    A.setPattern(J);
    const int particles = J.particles(), n = particles;
    ASSERT_EQ(A.blockRows(), particles);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto random = [&] {
      Eigen::Matrix3d B;
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) B(a, c) = u(rng);
      return B;
    };
    // Independent of A's layout: every block (i, j), j >= i, of J's pattern gets a value; the
    // dense matrix is built from them, with A_ji = A_ijᵀ.
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(3 * particles, 3 * particles);
    int upper = 0;
    for (int i = 0; i < particles; ++i)
      for (int k = J.rowBegin(i); k < J.rowEnd(i); ++k) {
        const int j = J.column(k);
        if (j < i) {
          EXPECT_EQ(A.upperSlot(k), -1);
          continue;
        }
        Eigen::Matrix3d B = random();
        if (j == i) {
          B = (B + B.transpose()).eval();  // a diagonal block of a symmetric matrix
          A.setDiagonal(i, B);
        } else {
          ASSERT_GE(A.upperSlot(k), 0);
          // In two halves: addUpper accumulates.
          A.setUpper(A.upperSlot(k), 0.5 * B);
          A.addUpper(A.upperSlot(k), 0.5 * B);
          EXPECT_EQ(A.upperRow(A.upperSlot(k)), i);
          EXPECT_EQ(A.upperColumn(A.upperSlot(k)), j);
          dense.block<3, 3>(3 * j, 3 * i) = B.transpose();
          ++upper;
        }
        dense.block<3, 3>(3 * i, 3 * j) = B;
      }
    EXPECT_EQ(A.upperBlocks(), upper);
    EXPECT_EQ(A.toDense(), dense);

    // multiply() works on component-major vectors: element (a, i) at a n + i.
    const Eigen::VectorXd p = Eigen::VectorXd::NullaryExpr(3 * particles, [&] { return u(rng); });
    Eigen::VectorXd pParticleMajor(3 * particles);
    for (int i = 0; i < particles; ++i)
      for (int a = 0; a < 3; ++a) pParticleMajor[3 * i + a] = p[a * particles + i];
    const Eigen::VectorXd expected = dense * pParticleMajor;
    Eigen::VectorXd q(3 * particles);
    A.multiply(p.data(), q.data());
    double worst = 0.0;
    for (int i = 0; i < particles; ++i)
      for (int a = 0; a < 3; ++a)
        worst = std::max(worst, std::abs(q[a * particles + i] - expected[3 * i + a]));
    EXPECT_LT(worst, 1e-12) << "n = " << n;

    // Rows [begin, end) alone, as threads take them: the same bits as the whole product, and
    // no other row written.
    for (const int parts : {2, 3, 7}) {
      Eigen::VectorXd pieces = Eigen::VectorXd::Constant(3 * particles, 99.0);
      for (int k = 0; k < parts; ++k) {
        const int begin = particles * k / parts, end = particles * (k + 1) / parts;
        Eigen::VectorXd one = Eigen::VectorXd::Constant(3 * particles, 99.0);
        A.multiply(p.data(), one.data(), begin, end);
        for (int i = 0; i < particles; ++i)
          for (int a = 0; a < 3; ++a)
            if (i < begin || i >= end) {
              EXPECT_EQ(one[a * particles + i], 99.0) << "row " << i;
            }
        A.multiply(p.data(), pieces.data(), begin, end);
      }
      EXPECT_EQ((pieces.array() != q.array()).count(), 0)
          << "n = " << n << ", " << parts << " parts";
    }
  }
}

TEST(SymmetricBlockMatrix, RefusesAPatternThatIsNotSymmetric) {
  ForceJacobian J;
  J.beginPattern(3);
  J.addDx(0, 2, Eigen::Matrix3d::Identity());  // (0, 2) without (2, 0)
  J.endPattern();
  SymmetricBlockMatrix A;
  EXPECT_THROW(A.setPattern(J), std::logic_error);
}

}  // namespace
}  // namespace a3
