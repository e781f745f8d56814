#include "a3/gravity.h"

namespace a3 {

Gravity::Gravity(Eigen::VectorXd masses, const Eigen::Vector3d& g)
    : masses_(std::move(masses)), g_(g) {}

void Gravity::addForces(ConstPoints, ConstPoints, double, Points f) const {
  // F_i = m_i g
  f.noalias() += g_ * masses_.transpose();
}

double Gravity::potentialEnergy(ConstPoints x, double) const {
  // U = -Σ m_i g·x_i
  return -(g_.transpose() * x).dot(masses_);
}

}  // namespace a3
