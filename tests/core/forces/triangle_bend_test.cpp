// Baraff and Witkin's bend condition θ across the interior edges of a mesh, against theory:
// its gradient is θ's, rigid motions store no energy, a hinge bent by a known angle gives the
// closed-form moment, and the Gauss-Newton Jacobian is the exact one less the dropped term.

#include "forces/triangle_bend.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "effect_derivatives.h"

namespace a3 {
namespace {

using test::dense;
using test::energyOf;
using test::forcesOf;
using test::jacobianOf;
using test::minusEnergyGradient;
using test::numericJacobian;

// Two triangles (0, 2, 3) and (1, 3, 2) on the edge 2 → 3 along x, wings at y = ±h.
struct Hinge {
  std::vector<Eigen::Vector3i> triangles{{0, 2, 3}, {1, 3, 2}};
  double h1 = 1.0, h2 = 0.6, length = 1.5;
  // Wing 0 turned by α about the edge (out of the plane, towards +z).
  Eigen::Matrix3Xd bent(double alpha) const {
    Eigen::Matrix3Xd x(3, 4);
    x.col(0) = Eigen::Vector3d(0.4, h1 * std::cos(alpha), h1 * std::sin(alpha));
    x.col(1) = Eigen::Vector3d(0.9, -h2, 0);
    x.col(2) = Eigen::Vector3d(0, 0, 0);
    x.col(3) = Eigen::Vector3d(length, 0, 0);
    return x;
  }
};

// A 3 × 3 grid of particles (8 triangles, 8 interior edges), gently curved at rest.
struct Sheet {
  std::vector<Eigen::Vector3i> triangles;
  Eigen::Matrix3Xd rest{3, 9};
  Sheet() {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        rest.col(3 * i + j) = Eigen::Vector3d(0.5 * j, 0.1 * (j - 1) * (j - 1), 0.45 * i);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const int a = 3 * i + j;
        triangles.emplace_back(a, a + 4, a + 1);
        triangles.emplace_back(a, a + 3, a + 4);
      }
  }
  Eigen::Matrix3Xd deformed() const {
    Eigen::Matrix3Xd d(3, 9);
    d << 0.05, -0.02, 0.03, 0.01, 0.04, -0.03, 0.02, 0.00, 0.05,  //
        0.10, -0.05, 0.20, 0.00, 0.15, -0.10, 0.05, 0.12, -0.08,  //
        0.02, 0.03, -0.01, 0.04, 0.00, 0.02, -0.03, 0.01, 0.02;
    return rest + d;
  }
};

TEST(TriangleBend, FindsTheInteriorEdges) {
  const Sheet sheet;
  const TriangleBend e(sheet.triangles, sheet.rest, 1.0, 0.0);
  EXPECT_EQ(e.size(), 8);  // 4 cell diagonals, 2 + 2 edges between cells
}

TEST(TriangleBend, GradientIsThatOfTheAngle) {
  const Sheet sheet;
  const TriangleBend e(sheet.triangles, sheet.rest, 1.0, 0.0);
  Eigen::Matrix3Xd x = sheet.deformed();
  const double eps = 1e-6;
  for (int k = 0; k < e.size(); ++k) {
    const auto g = e.gradient(ConstPoints(x.data(), 3, 9), k);
    const auto p = e.particles(k);
    for (int c = 0; c < 4; ++c)
      for (int a = 0; a < 3; ++a) {
        Eigen::Matrix3Xd xp = x, xm = x;
        xp(a, p[c]) += eps;
        xm(a, p[c]) -= eps;
        const double numeric =
            (e.angle(ConstPoints(xp.data(), 3, 9), k) - e.angle(ConstPoints(xm.data(), 3, 9), k)) /
            (2 * eps);
        EXPECT_NEAR(g[c][a], numeric, 1e-7) << "hinge " << k << " vertex " << c;
      }
  }
}

TEST(TriangleBend, RigidMotionsOfTheRestShapeGiveNoForceAndNoEnergy) {
  const Sheet sheet;
  const TriangleBend e(sheet.triangles, sheet.rest, 0.02, 0.5);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(-0.3, 1, 0.4).normalized()).toRotationMatrix();
  const Eigen::Vector3d c(1, -2, 0.5), v0(0.2, 0.3, -0.1), omega(0.5, 1.5, -0.7);
  Eigen::Matrix3Xd x(3, 9), v(3, 9);
  for (int p = 0; p < 9; ++p) {
    x.col(p) = R * sheet.rest.col(p) + c;
    v.col(p) = v0 + omega.cross(x.col(p) - c);
  }
  EXPECT_NEAR(energyOf(e, x), 0.0, 1e-24);
  EXPECT_LT(forcesOf(e, x, v).norm(), 1e-12);
  // The rest angles are not all zero: the sheet is curved.
  double largest = 0.0;
  for (int k = 0; k < e.size(); ++k) largest = std::max(largest, std::abs(e.restAngle(k)));
  EXPECT_GT(largest, 0.1);
}

TEST(TriangleBend, ForcesAreMinusTheGradientOfTheEnergy) {
  const Sheet sheet;
  const TriangleBend e(sheet.triangles, sheet.rest, 0.02, 0.0);
  const Eigen::Matrix3Xd x = sheet.deformed();
  const Eigen::Matrix3Xd f = forcesOf(e, x, Eigen::Matrix3Xd::Zero(3, 9));
  EXPECT_GT(f.norm(), 1e-3);
  EXPECT_LT((f - minusEnergyGradient(e, x)).norm(), 1e-6 * f.norm());
}

// A flat hinge bent by α: θ = -α (wing 0 turned towards +z, the sign triangle_bend.h's θ gives
// it), E = ½ k_e α² with k_e = stiffness × 3 |e|² / (A_1 + A_2), and on each wing a force
// perpendicular to its triangle whose moment about the edge is k_e α, turning it back; the
// forces sum to zero.
TEST(TriangleBend, AHingeBentByAKnownAngleGivesTheClosedFormMoment) {
  const Hinge hinge;
  const double stiffness = 0.05;
  const TriangleBend e(hinge.triangles, hinge.bent(0.0), stiffness, 0.0);
  ASSERT_EQ(e.size(), 1);
  const double area = 0.5 * hinge.length * (hinge.h1 + hinge.h2);
  const double ke = stiffness * 3 * hinge.length * hinge.length / area;
  EXPECT_NEAR(e.stiffness(0), ke, 1e-14);
  const Eigen::Vector3d axis(1, 0, 0);
  for (const double alpha : {-0.5, 0.1, 0.8, 2.0}) {
    const Eigen::Matrix3Xd x = hinge.bent(alpha);
    EXPECT_NEAR(e.angle(ConstPoints(x.data(), 3, 4), 0), -alpha, 1e-14);
    EXPECT_NEAR(energyOf(e, x), 0.5 * ke * alpha * alpha, 1e-13);
    const Eigen::Matrix3Xd f = forcesOf(e, x, Eigen::Matrix3Xd::Zero(3, 4));
    // Moments about the edge (through the origin, along x): wing 0's turns it back by -k_e α,
    // wing 1's the other way.
    const double moment0 = axis.dot(x.col(0).cross(f.col(0)));
    const double moment1 = axis.dot(x.col(1).cross(f.col(1)));
    EXPECT_NEAR(moment0, -ke * alpha, 1e-12) << alpha;
    EXPECT_NEAR(moment1, ke * alpha, 1e-12) << alpha;
    // Each wing's force is normal to its triangle: |F_0| = k_e α / h_1, |F_1| = k_e α / h_2.
    EXPECT_NEAR(f.col(0).norm(), ke * std::abs(alpha) / hinge.h1, 1e-12);
    EXPECT_NEAR(f.col(1).norm(), ke * std::abs(alpha) / hinge.h2, 1e-12);
    EXPECT_NEAR(f.col(0).dot(x.col(0)), 0.0, 1e-12);
    EXPECT_LT(f.rowwise().sum().norm(), 1e-12);
    // No net torque either.
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    for (int p = 0; p < 4; ++p) torque += x.col(p).cross(f.col(p));
    EXPECT_LT(torque.norm(), 1e-12);
  }
}

// ∂F/∂x = -k_e (∇θ ∇θᵀ + (θ - θ_0) ∇∇θ): the effect keeps the first term. At a rest shape
// (θ = θ_0) that is the whole Jacobian; bent, the difference from central differences of the
// forces is the dropped term, with ∇∇θ from central differences of the analytic gradient.
TEST(TriangleBend, GaussNewtonJacobianIsTheExactOneLessTheDroppedTerm) {
  const Sheet sheet;
  const double stiffness = 0.02;
  const TriangleBend e(sheet.triangles, sheet.rest, stiffness, 0.0);
  const Eigen::Matrix3Xd zero = Eigen::Matrix3Xd::Zero(3, 9);
  // At rest, rotated.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  const Eigen::Matrix3Xd atRest = R * sheet.rest;
  const Eigen::MatrixXd K0 = dense(jacobianOf(e, atRest, zero), true);
  EXPECT_GT(K0.norm(), 1e-3);
  EXPECT_LT((K0 - numericJacobian(e, atRest, zero, true)).norm(), 1e-6 * K0.norm());

  // Bent: K_numeric - K = -Σ k_e (θ - θ_0) ∇∇θ.
  const Eigen::Matrix3Xd x = sheet.deformed();
  const Eigen::MatrixXd K = dense(jacobianOf(e, x, zero), true);
  const Eigen::MatrixXd Kn = numericJacobian(e, x, zero, true);
  Eigen::MatrixXd dropped = Eigen::MatrixXd::Zero(27, 27);
  const double eps = 1e-6;
  for (int k = 0; k < e.size(); ++k) {
    const auto p = e.particles(k);
    const double c = e.angle(ConstPoints(x.data(), 3, 9), k) - e.restAngle(k);
    for (int j = 0; j < 4; ++j)
      for (int b = 0; b < 3; ++b) {
        Eigen::Matrix3Xd xp = x, xm = x;
        xp(b, p[j]) += eps;
        xm(b, p[j]) -= eps;
        const auto gp = e.gradient(ConstPoints(xp.data(), 3, 9), k);
        const auto gm = e.gradient(ConstPoints(xm.data(), 3, 9), k);
        for (int i = 0; i < 4; ++i)
          dropped.block<3, 1>(3 * p[i], 3 * p[j] + b) -=
              e.stiffness(k) * c * (gp[i] - gm[i]) / (2 * eps);
      }
  }
  EXPECT_GT((Kn - K).norm(), 1e-2 * K.norm()) << "too little bent to tell the terms apart";
  EXPECT_LT((Kn - K - dropped).norm(), 1e-5 * Kn.norm());
}

TEST(TriangleBend, DampingJacobianMatchesCentralDifferences) {
  const Sheet sheet;
  const TriangleBend e(sheet.triangles, sheet.rest, 0.02, 0.3);
  const Eigen::Matrix3Xd x = sheet.deformed();
  Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, 9);
  for (int p = 0; p < 9; ++p) v.col(p) = Eigen::Vector3d(0.1 * p, -0.2, 0.3 * (p % 3));
  const Eigen::MatrixXd D = dense(jacobianOf(e, x, v), false);
  const Eigen::MatrixXd Dn = numericJacobian(e, x, v, false);
  EXPECT_GT(Dn.norm(), 1e-3);
  EXPECT_LT((D - Dn).norm(), 1e-6 * Dn.norm());
}

TEST(TriangleBend, StiffnessMatrixIsSymmetricAndPositiveSemidefinite) {
  const Sheet sheet;
  const TriangleBend e(sheet.triangles, sheet.rest, 0.02, 0.0);
  const Eigen::Matrix3Xd x = sheet.deformed();
  const Eigen::MatrixXd K = dense(jacobianOf(e, x, Eigen::Matrix3Xd::Zero(3, 9)), true);
  EXPECT_LT((K - K.transpose()).norm(), 1e-14 * K.norm());
  const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(-K).eigenvalues();
  EXPECT_GT(lambda.minCoeff(), -1e-12 * lambda.maxCoeff());
}

TEST(TriangleBend, RefusesBadInputNamingTheField) {
  const Sheet sheet;
  auto message = [&](const std::vector<Eigen::Vector3i>& tris, double k, double d) -> std::string {
    try {
      TriangleBend(tris, sheet.rest, k, d);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(sheet.triangles, -1, 0).find("stiffness: found -1"), std::string::npos);
  EXPECT_NE(message(sheet.triangles, 1, -3).find("damping: found -3"), std::string::npos);
  EXPECT_NE(message({{0, 1, 3}, {1, 3, 4}}, 1, 0).find("same direction"), std::string::npos);
  EXPECT_NE(message({{0, 1, 3}, {1, 0, 4}, {0, 1, 5}}, 1, 0).find("shared by 3"),
            std::string::npos);
  EXPECT_NE(message({{0, 1, 30}}, 1, 0).find("particle 30"), std::string::npos);
}

}  // namespace
}  // namespace a3
