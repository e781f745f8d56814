#include "forces/viscous_drag.h"

#include "a3/force_jacobian.h"
#include "parallel/kernel_clones.h"

namespace a3 {

namespace {
// f_q -= k v_q for q in [0, count), coordinate by coordinate.
A3_KERNEL_BODY void subtractDragBody(double* __restrict f, const double* __restrict v, double k,
                                     long count) {
  for (long q = 0; q < count; ++q) f[q] -= k * v[q];
}
A3_KERNEL_CLONES(subtractDrag, subtractDragBody)
}  // namespace

void ViscousDrag::addForces(ConstPoints x, ConstPoints v, double t, Points f) const {
  addRangeForces(x, v, t, f, 0, static_cast<int>(f.cols()));
}

void ViscousDrag::addRangeForces(ConstPoints, ConstPoints v, double, Points f, int begin,
                                 int end) const {
  // F_i = -k v_i
  subtractDrag(f.data() + 3 * long(begin), v.data() + 3 * long(begin), k_, 3 * long(end - begin));
}

void ViscousDrag::addJacobians(ConstPoints x, ConstPoints v, double t, ForceJacobian& J) const {
  addRangeJacobians(x, v, t, J, 0, static_cast<int>(v.cols()));
}

void ViscousDrag::addRangeJacobians(ConstPoints, ConstPoints, double, ForceJacobian& J, int begin,
                                    int end) const {
  // ∂F_i/∂v_i = -k I
  const Eigen::Matrix3d D = -k_ * Eigen::Matrix3d::Identity();
  for (int i = begin; i < end; ++i) J.addDv(i, i, D);
}

}  // namespace a3
