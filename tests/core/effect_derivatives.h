#pragma once
// Central differences of an effect's energy and forces, and its analytic Jacobian as a dense
// matrix, for tests of forces against energies and Jacobians against forces.

#include <Eigen/Core>

#include "a3/effect.h"
#include "a3/force_jacobian.h"
#include "dense_jacobian.h"

namespace a3::test {

/// F(x, v) of one effect alone.
inline Eigen::Matrix3Xd forcesOf(const Effect& e, const Eigen::Matrix3Xd& x,
                                 const Eigen::Matrix3Xd& v) {
  const Eigen::Index n = x.cols();
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, n);
  e.addForces(ConstPoints(x.data(), 3, n), ConstPoints(v.data(), 3, n), 0, Points(f.data(), 3, n));
  return f;
}

inline double energyOf(const Effect& e, const Eigen::Matrix3Xd& x) {
  return e.potentialEnergy(ConstPoints(x.data(), 3, x.cols()), 0);
}

/// -∂U/∂x by central differences.
inline Eigen::Matrix3Xd minusEnergyGradient(const Effect& e, const Eigen::Matrix3Xd& x,
                                            double eps = 1e-6) {
  Eigen::Matrix3Xd g(3, x.cols());
  for (Eigen::Index c = 0; c < 3 * x.cols(); ++c) {
    Eigen::Matrix3Xd xp = x, xm = x;
    xp(c % 3, c / 3) += eps;
    xm(c % 3, c / 3) -= eps;
    g(c % 3, c / 3) = -(energyOf(e, xp) - energyOf(e, xm)) / (2 * eps);
  }
  return g;
}

/// ∂F/∂x (positionPart) or ∂F/∂v by central differences of the forces, particle-major.
inline Eigen::MatrixXd numericJacobian(const Effect& e, const Eigen::Matrix3Xd& x,
                                       const Eigen::Matrix3Xd& v, bool positionPart,
                                       double eps = 1e-6) {
  const Eigen::Index n = x.cols();
  Eigen::MatrixXd out(3 * n, 3 * n);
  for (Eigen::Index c = 0; c < 3 * n; ++c) {
    Eigen::Matrix3Xd xp = x, xm = x, vp = v, vm = v;
    (positionPart ? xp : vp)(c % 3, c / 3) += eps;
    (positionPart ? xm : vm)(c % 3, c / 3) -= eps;
    const Eigen::Matrix3Xd df = (forcesOf(e, xp, vp) - forcesOf(e, xm, vm)) / (2 * eps);
    out.col(c) = Eigen::Map<const Eigen::VectorXd>(df.data(), 3 * n);
  }
  return out;
}

/// The effect's own ∂F/∂x and ∂F/∂v at (x, v), on the pattern it records.
inline ForceJacobian jacobianOf(const Effect& e, const Eigen::Matrix3Xd& x,
                                const Eigen::Matrix3Xd& v) {
  ForceJacobian J;
  const ConstPoints cx(x.data(), 3, x.cols()), cv(v.data(), 3, v.cols());
  J.beginPattern(static_cast<int>(x.cols()));
  e.addJacobians(cx, cv, 0, J);
  J.endPattern();
  J.setZero();
  e.addJacobians(cx, cv, 0, J);
  return J;
}

}  // namespace a3::test
