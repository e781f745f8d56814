// Baraff and Witkin's stretch and shear conditions on triangles, against theory: rigid motions
// store no energy, forces are minus the energy's gradient, the Jacobians are the forces'
// derivatives, and one triangle stretched or sheared gives the closed form.

#include "forces/triangle_stretch_shear.h"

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

// A patch of four triangles around a centre particle, rest (u, v) not a square grid.
struct Patch {
  std::vector<Eigen::Vector3i> triangles{{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  Eigen::Matrix2Xd uv;
  Patch() : uv(2, 5) { uv << 0, 1.1, 1.0, -0.1, 0.45, 0, 0.05, 0.9, 1.0, 0.5; }
  // The rest shape in space, moved by a rotation R and a translation c.
  Eigen::Matrix3Xd placed(const Eigen::Matrix3d& R, const Eigen::Vector3d& c) const {
    Eigen::Matrix3Xd x(3, uv.cols());
    for (int p = 0; p < uv.cols(); ++p) x.col(p) = R * Eigen::Vector3d(uv(0, p), uv(1, p), 0) + c;
    return x;
  }
};

Eigen::Matrix3d someRotation() {
  return Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
}

// The patch's rest shape, stretched, sheared and lifted out of its plane.
Eigen::Matrix3Xd deformed(const Patch& patch) {
  Eigen::Matrix3Xd x = patch.placed(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  Eigen::Matrix3Xd d(3, 5);
  d << 0.10, 0.25, 0.12, -0.05, 0.03,  //
      0.02, -0.04, 0.20, 0.11, 0.07,   //
      0.05, -0.10, 0.15, 0.02, 0.30;
  return x + d;
}

Eigen::Matrix3Xd someVelocities() {
  Eigen::Matrix3Xd v(3, 5);
  v << 0.3, -0.2, 0.1, 0.5, -0.4,  //
      0.1, 0.4, -0.3, 0.2, 0.0,    //
      -0.2, 0.1, 0.6, -0.1, 0.3;
  return v;
}

TEST(TriangleStretchShear, RigidMotionsOfTheRestShapeGiveNoForceAndNoEnergy) {
  const Patch patch;
  const Eigen::Matrix3d R = someRotation();
  const Eigen::Vector3d c(0.3, -1.2, 2.0), v0(0.5, -0.1, 0.2), omega(0.4, -1.1, 0.8);
  const Eigen::Matrix3Xd x = patch.placed(R, c);
  // A rigid velocity field v = v0 + ω × (x - c): the dampers see no strain rate either.
  Eigen::Matrix3Xd v(3, 5);
  for (int p = 0; p < 5; ++p) v.col(p) = v0 + omega.cross(x.col(p) - c);
  for (const auto& [stretch, shear] : {std::pair{500.0, 0.0}, {0.0, 80.0}, {500.0, 80.0}}) {
    const TriangleStretchShear e(patch.triangles, patch.uv, stretch, shear, 0.1);
    EXPECT_NEAR(energyOf(e, x), 0.0, 1e-20) << stretch << " " << shear;
    EXPECT_LT(forcesOf(e, x, v).norm(), 1e-11) << stretch << " " << shear;
    for (int k = 0; k < e.size(); ++k)
      EXPECT_LT(e.strains(ConstPoints(x.data(), 3, 5), k).norm(), 1e-14);
  }
}

TEST(TriangleStretchShear, ForcesAreMinusTheGradientOfTheEnergy) {
  const Patch patch;
  const Eigen::Matrix3Xd x = deformed(patch), v = Eigen::Matrix3Xd::Zero(3, 5);
  for (const auto& [stretch, shear] : {std::pair{500.0, 0.0}, {0.0, 80.0}, {500.0, 80.0}}) {
    const TriangleStretchShear e(patch.triangles, patch.uv, stretch, shear, 0.0);
    const Eigen::Matrix3Xd f = forcesOf(e, x, v);
    EXPECT_GT(f.norm(), 1.0);
    EXPECT_LT((f - minusEnergyGradient(e, x)).norm(), 1e-6 * f.norm()) << stretch << " " << shear;
  }
}

TEST(TriangleStretchShear, ExactJacobiansMatchCentralDifferences) {
  const Patch patch;
  const Eigen::Matrix3Xd x = deformed(patch), zero = Eigen::Matrix3Xd::Zero(3, 5);
  const Eigen::Matrix3Xd v = someVelocities();
  const TriangleStretchShear e(patch.triangles, patch.uv, 500.0, 80.0, 0.05,
                               TriangleJacobian::kExact);
  // ∂F/∂x at rest velocities (where the dampers' left-out ∂F/∂x is zero) ...
  const Eigen::MatrixXd Kn = numericJacobian(e, x, zero, true);
  const Eigen::MatrixXd K = dense(jacobianOf(e, x, zero), true);
  EXPECT_LT((K - Kn).norm(), 1e-6 * Kn.norm());
  // ... and ∂F/∂v at any velocity (the damping force is linear in v).
  const Eigen::MatrixXd Dn = numericJacobian(e, x, v, false);
  const Eigen::MatrixXd D = dense(jacobianOf(e, x, v), false);
  EXPECT_GT(Dn.norm(), 1.0);
  EXPECT_LT((D - Dn).norm(), 1e-6 * Dn.norm());
  EXPECT_LT((D - D.transpose()).norm(), 1e-12 * D.norm());
}

// A compressed and sheared patch: there the exact Hessian is indefinite, the kDefinite one is
// symmetric and -∂F/∂x positive semidefinite; on a stretched patch without shear the two agree.
TEST(TriangleStretchShear, DefiniteJacobianIsSymmetricAndPositiveSemidefinite) {
  const Patch patch;
  Eigen::Matrix3Xd x = deformed(patch);
  x.row(0) *= 0.7;  // compressed along u
  const Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, 5);
  const TriangleStretchShear definite(patch.triangles, patch.uv, 500.0, 80.0, 0.0);
  const TriangleStretchShear exact(patch.triangles, patch.uv, 500.0, 80.0, 0.0,
                                   TriangleJacobian::kExact);
  const Eigen::MatrixXd K = dense(jacobianOf(definite, x, v), true);
  EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
  const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(-K).eigenvalues();
  EXPECT_GT(lambda.minCoeff(), -1e-9 * lambda.maxCoeff());
  const Eigen::MatrixXd Ke = dense(jacobianOf(exact, x, v), true);
  const Eigen::VectorXd lambdaExact =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(-Ke).eigenvalues();
  EXPECT_LT(lambdaExact.minCoeff(), -1e-3 * lambdaExact.maxCoeff()) << "the case is not one "
                                                                       "that needs projecting";

  // Uniform stretch along u and v (no shear): nothing to drop.
  Eigen::Matrix3Xd y = patch.placed(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  y.row(0) *= 1.2;
  y.row(1) *= 1.1;
  const TriangleStretchShear definiteStretch(patch.triangles, patch.uv, 500.0, 0.0, 0.0);
  EXPECT_LT((dense(jacobianOf(definiteStretch, y, v), true) -
             numericJacobian(definiteStretch, y, v, true))
                .norm(),
            1e-5);
}

// One right triangle of rest area ½, u along x, v along y, stretched by s along u:
// w_u = (s, 0, 0), C_u = a (s - 1), E = ½ k a (s - 1)², and the force on the vertex at u = 1
// is -k a (s - 1) x̂ (the one at the origin gets the opposite, the one at v = 1 none).
TEST(TriangleStretchShear, UniaxialStretchOfOneTriangleMatchesTheClosedForm) {
  const std::vector<Eigen::Vector3i> tri{{0, 1, 2}};
  Eigen::Matrix2Xd uv(2, 3);
  uv << 0, 1, 0, 0, 0, 1;
  const double k = 300.0, a = 0.5;
  const TriangleStretchShear e(tri, uv, k, 50.0, 0.0);
  for (const double s : {0.8, 1.01, 1.3}) {
    Eigen::Matrix3Xd x(3, 3);
    x << 0, s, 0, 0, 0, 1, 0, 0, 0;
    const Eigen::Matrix3Xd f = forcesOf(e, x, Eigen::Matrix3Xd::Zero(3, 3));
    EXPECT_NEAR(energyOf(e, x), 0.5 * k * a * (s - 1) * (s - 1), 1e-12);
    EXPECT_LT((f.col(1) - Eigen::Vector3d(-k * a * (s - 1), 0, 0)).norm(), 1e-12) << s;
    EXPECT_LT((f.col(0) - Eigen::Vector3d(k * a * (s - 1), 0, 0)).norm(), 1e-12) << s;
    EXPECT_LT(f.col(2).norm(), 1e-12) << s;
    const Eigen::Vector3d strains = e.strains(ConstPoints(x.data(), 3, 3), 0);
    EXPECT_NEAR(strains[0], s - 1, 1e-15);
    EXPECT_NEAR(strains[1], 0.0, 1e-15);
    EXPECT_NEAR(strains[2], 0.0, 1e-15);
  }
}

// Pure shear by an angle φ: w_u = (cos φ/2, sin φ/2, 0), w_v = (sin φ/2, cos φ/2, 0) (both of
// unit length), C_s = a sin φ, E = ½ k_s a sin² φ, and the forces on the vertices at u = 1 and
// at v = 1 are -k_s a sin φ w_v and -k_s a sin φ w_u.
TEST(TriangleStretchShear, PureShearOfOneTriangleMatchesTheClosedForm) {
  const std::vector<Eigen::Vector3i> tri{{0, 1, 2}};
  Eigen::Matrix2Xd uv(2, 3);
  uv << 0, 1, 0, 0, 0, 1;
  const double k = 70.0, a = 0.5;
  const TriangleStretchShear e(tri, uv, 1000.0, k, 0.0);
  for (const double phi : {-0.3, 0.05, 0.6}) {
    const Eigen::Vector3d wu(std::cos(phi / 2), std::sin(phi / 2), 0);
    const Eigen::Vector3d wv(std::sin(phi / 2), std::cos(phi / 2), 0);
    Eigen::Matrix3Xd x(3, 3);
    x.col(0) = Eigen::Vector3d(0.2, -0.1, 0.4);
    x.col(1) = x.col(0) + wu;
    x.col(2) = x.col(0) + wv;
    const Eigen::Matrix3Xd f = forcesOf(e, x, Eigen::Matrix3Xd::Zero(3, 3));
    EXPECT_NEAR(energyOf(e, x), 0.5 * k * a * std::sin(phi) * std::sin(phi), 1e-10) << phi;
    EXPECT_LT((f.col(1) + k * a * std::sin(phi) * wv).norm(), 1e-10) << phi;
    EXPECT_LT((f.col(2) + k * a * std::sin(phi) * wu).norm(), 1e-10) << phi;
    EXPECT_LT((f.col(0) + f.col(1) + f.col(2)).norm(), 1e-10) << phi;
  }
}

TEST(TriangleStretchShear, RefusesBadInputNamingTheField) {
  const Patch patch;
  auto message = [&](double stretch, double shear, double damping) -> std::string {
    try {
      TriangleStretchShear(patch.triangles, patch.uv, stretch, shear, damping);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(-1, 0, 0).find("stretch: found -1"), std::string::npos) << message(-1, 0, 0);
  EXPECT_NE(message(1, -2, 0).find("shear: found -2"), std::string::npos);
  EXPECT_NE(message(1, 1, -0.5).find("damping: found -0.5"), std::string::npos);
  EXPECT_NE(message(1, 1, NAN).find("damping"), std::string::npos);
  Eigen::Matrix2Xd flat(2, 3);
  flat << 0, 1, 2, 0, 1, 2;
  EXPECT_THROW(TriangleStretchShear({{0, 1, 2}}, flat, 1, 1, 0), std::invalid_argument);
  EXPECT_THROW(TriangleStretchShear({{0, 1, 7}}, patch.uv, 1, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace a3
