#include "a3/viscous_drag.h"

#include "a3/force_jacobian.h"

namespace a3 {

void ViscousDrag::addForces(ConstPoints x, ConstPoints v, double t, Points f) const {
  addRangeForces(x, v, t, f, 0, static_cast<int>(f.cols()));
}

void ViscousDrag::addRangeForces(ConstPoints, ConstPoints v, double, Points f, int begin,
                                 int end) const {
  // F_i = -k v_i
  f.middleCols(begin, end - begin) -= k_ * v.middleCols(begin, end - begin);
}

void ViscousDrag::addJacobians(ConstPoints, ConstPoints v, double, ForceJacobian& J) const {
  // ∂F_i/∂v_i = -k I
  const Eigen::Matrix3d D = -k_ * Eigen::Matrix3d::Identity();
  for (Eigen::Index i = 0; i < v.cols(); ++i) J.addDv(static_cast<int>(i), static_cast<int>(i), D);
}

}  // namespace a3
