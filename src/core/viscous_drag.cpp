#include "a3/viscous_drag.h"

#include "a3/force_jacobian.h"

namespace a3 {

void ViscousDrag::addForces(ConstPoints, ConstPoints v, double, Points f) const {
  // F_i = -k v_i
  f -= k_ * v;
}

void ViscousDrag::addJacobians(ConstPoints, ConstPoints v, double, ForceJacobian& J) const {
  // ∂F_i/∂v_i = -k I
  const Eigen::Matrix3d D = -k_ * Eigen::Matrix3d::Identity();
  for (Eigen::Index i = 0; i < v.cols(); ++i) J.addDv(static_cast<int>(i), static_cast<int>(i), D);
}

}  // namespace a3
