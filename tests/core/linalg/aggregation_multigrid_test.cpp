// Aggregation multigrid against its definition (A_c = Pᵀ A P, aggregates of at most four, the
// ℓ1 smoother's M >= A, the rigid modes, the exact solve on small systems, B symmetric positive
// definite) and against its purpose: conjugate gradients preconditioned by it take
// iterations that grow far more slowly with the grid than block Jacobi's, which double as the
// grid's side doubles.

#include "linalg/aggregation_multigrid.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "a3/force_jacobian.h"
#include "linalg/symmetric_block_matrix.h"
#include "steppers/implicit_euler.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

// Implicit Euler's matrix A = M - h ∂F/∂v - h² ∂F/∂x of a system in its current state, with
// the particles in `pinned` made identity rows and columns, as the stepper makes them.
struct ImplicitMatrix {
  ForceJacobian J;
  SymmetricBlockMatrix A;
  std::vector<char> pinned;

  ImplicitMatrix(const MechanicalSystem& ms, double h, bool pinThePins) {
    const int n = ms.particleCount();
    const ConstPoints x = positions(ms.state()), v = velocities(ms.state());
    J.beginPattern(n);
    ms.addForceJacobians(x, v, ms.time(), J);
    J.endPattern();
    J.setZero();
    ms.addForceJacobians(x, v, ms.time(), J);
    A.setPattern(J);
    pinned.assign(n, 0);
    if (pinThePins)
      for (const Pin& p : ms.pins()) pinned[p.particle] = 1;
    for (int i = 0; i < n; ++i)
      for (int k = J.rowBegin(i); k < J.rowEnd(i); ++k) {
        const int j = J.column(k);
        if (j < i) continue;
        Eigen::Matrix3d B = -(h * h) * J.dx(k);
        if (J.hasDv(k)) B -= h * J.dv(k);
        if (i == j) {
          B.diagonal().array() += ms.masses()[i];
          if (pinned[i]) B.setIdentity();
          A.setDiagonal(i, B);
        } else {
          if (pinned[i] || pinned[j]) B.setZero();
          A.setUpper(A.upperSlot(k), B);
        }
      }
  }
};

// Component-major (a n + i) dense form of A, the layout the vectors use.
Eigen::MatrixXd componentMajor(const SymmetricBlockMatrix& A) {
  const int n = A.blockRows();
  const Eigen::MatrixXd D = A.toDense();  // particle-major, row 3i + a
  Eigen::MatrixXd out(3 * n, 3 * n);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      for (int j = 0; j < n; ++j)
        for (int c = 0; c < 3; ++c) out(a * n + i, c * n + j) = D(3 * i + a, 3 * j + c);
  return out;
}

// A swinging cloth a moment into its fall, so that its springs are stretched and bent.
ClothSystem swingingCloth(int n) {
  ClothParams p = ClothParams::classic();
  p.n = n;
  ClothSystem cloth(p);
  ImplicitEuler ie;
  for (int k = 0; k < 20; ++k) ie.takeStep(cloth, 1.0 / 60);
  return cloth;
}

// A cloth of n x n a moment into its fall, its implicit matrix at step h, and the hierarchy
// built on it.
struct Hierarchy {
  ClothSystem cloth;
  ImplicitMatrix im;
  AggregationMultigrid mg;
  Hierarchy(int n, double h, bool pinThePins) : cloth(swingingCloth(n)), im(cloth, h, pinThePins) {
    mg.build(im.A, positions(cloth.state()), im.pinned);
  }
};

// CG from zero on A x = b to ||r|| <= tol ||b||, preconditioned by `mg` (or by block
// Jacobi when mg is null); returns the iterations.
int iterationsToSolve(const SymmetricBlockMatrix& A, AggregationMultigrid* mg,
                      const Eigen::VectorXd& b, double tol) {
  const int n = A.blockRows(), m = 3 * n;
  Eigen::MatrixXd blockInverse(9, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d P = A.diagonal(i).inverse();
    for (int e = 0; e < 9; ++e) blockInverse(e, i) = P(e / 3, e % 3);
  }
  auto precondition = [&](const Eigen::VectorXd& r, Eigen::VectorXd& s) {
    if (mg) {
      mg->apply(A, r.data(), s.data());
      return;
    }
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) {
        s[a * n + i] = 0.0;
        for (int c = 0; c < 3; ++c) s[a * n + i] += blockInverse(3 * a + c, i) * r[c * n + i];
      }
  };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m), r = b, s(m), p, q(m);
  precondition(r, s);
  p = s;
  double rs = r.dot(s);
  int it = 0;
  while (r.norm() > tol * b.norm() && it < 10 * m) {
    A.multiply(p.data(), q.data());
    const double alpha = rs / p.dot(q);
    x += alpha * p;
    r -= alpha * q;
    precondition(r, s);
    const double rsNew = r.dot(s);
    p = s + (rsNew / rs) * p;
    rs = rsNew;
    ++it;
  }
  return it;
}

TEST(AggregationMultigrid, CoarseMatricesArePtAPOfSmallAggregatesWithRigidModes) {
  Hierarchy built(12, 1.0 / 60, true);
  auto& [cloth, im, mg] = built;
  ASSERT_GE(mg.levels(), 2);
  for (int level = 0; level + 1 < mg.levels(); ++level) {
    const SymmetricBlockMatrix& fine = level == 0 ? im.A : mg.coarseMatrix(level);
    const int nodes = level == 0 ? mg.particles(0) : mg.particles(level) / 2;
    const int coarseNodes = mg.particles(level + 1) / 2;
    std::vector<int> members(coarseNodes, 0);
    for (int node = 0; node < nodes; ++node) {
      const int I = mg.aggregates(level)[node];
      if (level == 0 && im.pinned[node]) {
        EXPECT_EQ(I, -1) << "a pin joined an aggregate";
        continue;
      }
      ASSERT_GE(I, 0) << "node " << node << " of level " << level << " joined no aggregate";
      ASSERT_LT(I, coarseNodes);
      ++members[I];
    }
    // Three passes of pairing on the finest level, two below.
    const int most = level == 0 ? 8 : 4;
    for (int I = 0; I < coarseNodes; ++I) {
      EXPECT_GE(members[I], 1);
      EXPECT_LE(members[I], most);
    }
    EXPECT_LE(coarseNodes, nodes / 2) << "level " << level << " barely shrank";
    // P moves a translation member at offset d from its aggregate's centre by T + θ × d.
    const Eigen::MatrixXd P = mg.prolongation(level);
    if (level == 0) {
      // Column (a, 2I + 1), a rotation about axis a of aggregate I, moves member i by
      // e_a × (x_i - c_I), c_I the members' mean position; column (a, 2I) moves them by e_a.
      const ConstPoints x = positions(cloth.state());
      const int n = nodes, nc = mg.particles(1);
      std::vector<Eigen::Vector3d> centre(coarseNodes, Eigen::Vector3d::Zero());
      for (int i = 0; i < n; ++i)
        if (mg.aggregates(0)[i] >= 0)
          centre[mg.aggregates(0)[i]] += x.col(i) / members[mg.aggregates(0)[i]];
      double worst = 0.0;
      for (int i = 0; i < n; ++i) {
        const int I = mg.aggregates(0)[i];
        if (I < 0) continue;
        for (int a = 0; a < 3; ++a) {
          const Eigen::Vector3d turn = Eigen::Vector3d::Unit(a).cross(x.col(i) - centre[I]);
          for (int c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(P(c * n + i, a * nc + 2 * I + 1) - turn[c]));
            worst = std::max(worst, std::abs(P(c * n + i, a * nc + 2 * I) - (a == c)));
          }
        }
      }
      EXPECT_LT(worst, 1e-12);
    }
    const Eigen::MatrixXd expected = P.transpose() * componentMajor(fine) * P;
    Eigen::MatrixXd coarse = componentMajor(mg.coarseMatrix(level + 1));
    // The rotations' diagonal carries a relative 1e-9 that keeps it invertible.
    EXPECT_LT((coarse - expected).norm(), 1e-8 * expected.norm()) << "level " << level + 1;
  }
}

TEST(AggregationMultigrid, SolvesASmallSystemExactly) {
  // 5 x 5 = 25 particles <= kDense: one level, a dense factorization.
  Hierarchy built(5, 1.0 / 60, true);
  auto& [cloth, im, mg] = built;
  ASSERT_EQ(mg.levels(), 1);
  const int m = 3 * im.A.blockRows();
  const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(m, -1.0, 2.0);
  Eigen::VectorXd s(m), As(m);
  mg.apply(im.A, r.data(), s.data());
  im.A.multiply(s.data(), As.data());
  EXPECT_LT((As - r).norm(), 1e-12 * r.norm());
}

TEST(AggregationMultigrid, IsTheIdentityOnPinsAndSymmetricPositiveDefinite) {
  Hierarchy built(10, 1.0 / 60, true);
  auto& [cloth, im, mg] = built;
  const int n = im.A.blockRows(), m = 3 * n;
  Eigen::VectorXd r = Eigen::VectorXd::Random(m), s(m);
  mg.apply(im.A, r.data(), s.data());
  for (int i = 0; i < n; ++i) {
    if (!im.pinned[i]) continue;
    for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(s[a * n + i], r[a * n + i]);
  }
  // Plain CG needs B symmetric positive definite: uᵀ B w = wᵀ B u and uᵀ B u > 0.
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd u = Eigen::VectorXd::Random(m), w = Eigen::VectorXd::Random(m), Bu(m), Bw(m);
    mg.apply(im.A, u.data(), Bu.data());
    mg.apply(im.A, w.data(), Bw.data());
    EXPECT_NEAR(u.dot(Bw), w.dot(Bu), 1e-10 * u.norm() * Bw.norm());
    EXPECT_GT(u.dot(Bu), 0.0);
  }
}

TEST(AggregationMultigrid, TheL1SmootherDominatesTheMatrix) {
  // The smoother's M - A is positive semidefinite on every level (so the sweep converges for
  // any such A), checked densely on the M the hierarchy built, and M is no larger than the
  // scaled l1 bound needs: its diagonal blocks are A's with c_ia added on the diagonal,
  // c_ia = Σ_{j≠i} Σ_b |A_ij(a, b)| sqrt(A_ii(a, a) / A_jj(b, b)).
  Hierarchy built(16, 1.0 / 30, false);
  auto& [cloth, im, mg] = built;
  ASSERT_GE(mg.levels(), 2);
  for (int level = 0; level < 2; ++level) {
    const SymmetricBlockMatrix& A = level == 0 ? im.A : mg.coarseMatrix(level);
    const Eigen::MatrixXd dense = componentMajor(A);
    const Eigen::MatrixXd M = mg.smoother(level);
    const int n = A.blockRows();
    ASSERT_EQ(M.rows(), 3 * n);
    Eigen::MatrixXd bound = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) {
        for (int c = 0; c < 3; ++c) bound(a * n + i, c * n + i) = dense(a * n + i, c * n + i);
        for (int j = 0; j < n; ++j)
          for (int b = 0; b < 3; ++b)
            if (j != i && dense(b * n + j, b * n + j) > 0)
              bound(a * n + i, a * n + i) +=
                  std::abs(dense(a * n + i, b * n + j)) *
                  std::sqrt(dense(a * n + i, a * n + i) / dense(b * n + j, b * n + j));
      }
    EXPECT_LT((M - bound).norm(), 1e-9 * bound.norm()) << "level " << level;
    const Eigen::VectorXd eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M - dense).eigenvalues();
    EXPECT_GE(eigenvalues.minCoeff(), -1e-12 * M.norm()) << "level " << level;
  }
}

TEST(AggregationMultigrid, IterationsGrowFarMoreSlowlyWithTheGridThanBlockJacobis) {
  // CG from zero to 1e-8 on the same cloth at n = 16, 32, 64, 128 (its matrix a third of a
  // second into its fall, h = 1/60). Block Jacobi's iterations grow like the grid's side, the
  // square root of a condition number that grows like n²: about 4 times from 32 to 128.
  // Multigrid's coarse levels remove the smooth error that makes the condition number grow;
  // what is left grows about 1.5 times per doubling of n here (17, 27, 43, 58 when this was
  // written), against block Jacobi's 2 (34, 71, 146, 300).
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "CG on a 128 x 128 cloth, 40 s under the sanitizers: the other tests of this "
                  "file run the same code there";
#endif
  std::vector<int> jacobi, multigrid;
  for (int side : {16, 32, 64, 128}) {
    ClothSystem cloth = swingingCloth(side);
    ImplicitMatrix im(cloth, 1.0 / 60, true);
    const int m = 3 * im.A.blockRows();
    Eigen::VectorXd b = Eigen::VectorXd::Ones(m);
    for (int i = 0; i < im.A.blockRows(); ++i) {
      if (!im.pinned[i]) continue;
      for (int a = 0; a < 3; ++a) b[a * im.A.blockRows() + i] = 0.0;
    }
    AggregationMultigrid mg;
    mg.build(im.A, positions(cloth.state()), im.pinned);
    jacobi.push_back(iterationsToSolve(im.A, nullptr, b, 1e-8));
    multigrid.push_back(iterationsToSolve(im.A, &mg, b, 1e-8));
    RecordProperty("n" + std::to_string(side),
                   std::to_string(jacobi.back()) + " / " + std::to_string(multigrid.back()));
  }
  EXPECT_GT(jacobi[3], 3.5 * jacobi[1]);        // 32 -> 128: block Jacobi's grow 4 times
  EXPECT_LT(multigrid[3], 2.5 * multigrid[1]);  // multigrid's at most 2.5 times
  EXPECT_LT(4 * multigrid[3], jacobi[3]);
}

TEST(AggregationMultigrid, ImplicitEulerStepsTheSameClothWithEitherPreconditioner) {
  // Both solve the same linear systems to the same tolerance (relative 1e-5): over 2 s the
  // two cloths stay within a few millionths of the cloth's size of each other, with the
  // triangle model too, whose stiffer sheet is where multigrid pays.
  for (bool triangles : {false, true}) {
    ClothParams p = triangles ? withTriangles(ClothParams{}) : ClothParams{};
    p.n = 20;
    ClothSystem a(p), b(p);
    ImplicitEuler jacobi, multigrid;
    multigrid.setPreconditioner(ImplicitEuler::Preconditioner::kMultigrid);
    long iterationsA = 0, iterationsB = 0;
    for (int k = 0; k < 120; ++k) {
      jacobi.takeStep(a, 1.0 / 60);
      a.projectState();
      multigrid.takeStep(b, 1.0 / 60);
      b.projectState();
      ASSERT_TRUE(multigrid.lastStep().converged) << "step " << k;
      iterationsA += jacobi.lastStep().linearIterations;
      iterationsB += multigrid.lastStep().linearIterations;
    }
    EXPECT_GT(multigrid.multigrid().levels(), 1);
    const double apart = (positions(a.state()) - positions(b.state())).cwiseAbs().maxCoeff();
    EXPECT_LT(apart, 1e-4 * p.width) << (triangles ? "triangles" : "springs");
    EXPECT_LT(iterationsB, iterationsA) << (triangles ? "triangles" : "springs");
  }
}

}  // namespace
}  // namespace a3
