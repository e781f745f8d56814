#include "a3/gravity.h"

namespace a3 {

Gravity::Gravity(Eigen::VectorXd masses, const Eigen::Vector3d& g)
    : masses_(std::move(masses)), g_(g) {}

void Gravity::addForces(ConstPoints x, ConstPoints v, double t, Points f) const {
  addRangeForces(x, v, t, f, 0, static_cast<int>(f.cols()));
}

void Gravity::addRangeForces(ConstPoints, ConstPoints, double, Points f, int begin, int end) const {
  // F_i = m_i g, in one pass over the particles.
  double* pf = f.data();
  const double* m = masses_.data();
  const double gx = g_.x(), gy = g_.y(), gz = g_.z();
  for (int i = begin; i < end; ++i) {
    pf[3 * i] += m[i] * gx;
    pf[3 * i + 1] += m[i] * gy;
    pf[3 * i + 2] += m[i] * gz;
  }
}

double Gravity::potentialEnergy(ConstPoints x, double) const {
  // U = -Σ m_i g·x_i
  return -(g_.transpose() * x).dot(masses_);
}

}  // namespace a3
