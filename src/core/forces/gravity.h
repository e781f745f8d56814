#pragma once

#include <Eigen/Core>

#include "a3/effect.h"

namespace a3 {

/// Uniform gravity: F_i = m_i g.
class Gravity final : public Effect {
 public:
  Gravity(Eigen::VectorXd masses, const Eigen::Vector3d& g);
  std::string_view name() const override { return "gravity"; }
  void addForces(ConstPoints x, ConstPoints v, double t, Points f) const override;
  bool splitsByParticle() const override { return true; }
  void addRangeForces(ConstPoints x, ConstPoints v, double t, Points f, int begin,
                      int end) const override;
  /// No Jacobians (the force depends on neither x nor v), in any range.
  bool splitsJacobiansByParticle() const override { return true; }
  /// U = -Σ m_i g·x_i
  double potentialEnergy(ConstPoints x, double t) const override;
  const Eigen::Vector3d& acceleration() const { return g_; }

 private:
  Eigen::VectorXd masses_;
  Eigen::Vector3d g_;
  Eigen::Matrix3Xd weights_;  ///< m_i g, one column per particle
};

}  // namespace a3
