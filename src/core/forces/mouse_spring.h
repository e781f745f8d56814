#pragma once
// The mouse-drag spring: pulls one particle toward a point the user moves. It exists only while
// the user drags (added with addEffect when the drag starts, removed when it ends).

#include <Eigen/Core>

#include "a3/effect.h"

namespace a3 {

/// A zero-rest-length spring from particle i to a movable target: F_i = -k (x_i - target).
class MouseSpring final : public Effect {
 public:
  MouseSpring(int particle, const Eigen::Vector3d& target, double stiffness);
  std::string_view name() const override { return "mouse spring"; }
  void addForces(ConstPoints x, ConstPoints v, double t, Points f) const override;
  /// U = ½ k |x_i - target|²
  double potentialEnergy(ConstPoints x, double t) const override;

  int particle() const { return particle_; }
  const Eigen::Vector3d& target() const { return target_; }
  /// Moves the target (the mouse moved); the force changes from the next evaluation on.
  void setTarget(const Eigen::Vector3d& target) { target_ = target; }
  double stiffness() const { return k_; }

 private:
  int particle_;
  Eigen::Vector3d target_;
  double k_;
};

}  // namespace a3
