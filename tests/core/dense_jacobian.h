#pragma once
// A ForceJacobian as dense 3n×3n matrices, for tests that compare against dense algebra.

#include <Eigen/Core>

#include "a3/force_jacobian.h"

namespace a3::test {

/// The dense matrix of J's blocks: ∂F/∂x if positionPart, else ∂F/∂v.
inline Eigen::MatrixXd dense(const ForceJacobian& J, bool positionPart) {
  const int n = J.particles();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int i = 0; i < n; ++i)
    for (int k = J.rowBegin(i); k < J.rowEnd(i); ++k)
      out.block<3, 3>(3 * i, 3 * J.column(k)) = positionPart ? J.dx(k) : J.dv(k);
  return out;
}

}  // namespace a3::test
