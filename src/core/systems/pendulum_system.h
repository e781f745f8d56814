#pragma once

#include "a3/mechanical_system.h"

namespace a3 {

struct SystemType;

struct PendulumParams {
  Eigen::Vector3d anchor = Eigen::Vector3d(0, 1, 0);
  Eigen::Vector3d start = Eigen::Vector3d(1, 1, 0);  ///< the bob starts level with the anchor
  double mass = 1.0;
  double stiffness = 100.0;
  double restLength = 1.0;
  double drag = 0.1;
  double gravity = 9.8;
};

/// One particle hanging from a fixed point by a spring, with gravity and viscous drag.
/// Particle 0 is the (pinned) anchor, particle 1 the bob.
class PendulumSystem final : public MechanicalSystem {
 public:
  explicit PendulumSystem(const PendulumParams& p = {});
  const PendulumParams& params() const { return params_; }

 private:
  PendulumParams params_;
};

/// The pendulum as scene files spell it ("system": {"type": ...}).
const SystemType& pendulumSystemType();

}  // namespace a3
