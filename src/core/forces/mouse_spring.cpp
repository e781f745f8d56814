#include "forces/mouse_spring.h"

#include <stdexcept>

namespace a3 {

MouseSpring::MouseSpring(int particle, const Eigen::Vector3d& target, double stiffness)
    : particle_(particle), target_(target), k_(stiffness) {
  if (particle < 0) throw std::out_of_range("mouse spring on a negative particle index");
  if (!(stiffness >= 0.0)) throw std::invalid_argument("mouse spring stiffness must be >= 0");
}

void MouseSpring::addForces(ConstPoints x, ConstPoints, double, Points f) const {
  // F_i = -k (x_i - target)
  f.col(particle_) -= k_ * (x.col(particle_) - target_);
}

double MouseSpring::potentialEnergy(ConstPoints x, double) const {
  // U = ½ k |x_i - target|²
  return 0.5 * k_ * (x.col(particle_) - target_).squaredNorm();
}

}  // namespace a3
