#pragma once

#include "a3/mechanical_system.h"

namespace a3 {

struct SystemType;

struct ChainParams {
  int particles = 4;        ///< including the fixed endpoint
  double mass = 0.5;        ///< per particle
  double stiffness = 80.0;  ///< per spring
  double restLength = 0.5;
  double drag = 0.1;
  double gravity = 9.8;
  Eigen::Vector3d anchor = Eigen::Vector3d(0, 1, 0);
};

/// Particles joined in a line by springs, particle 0 fixed; it starts horizontal and falls.
class ChainSystem final : public MechanicalSystem {
 public:
  explicit ChainSystem(const ChainParams& p = {});
  const ChainParams& params() const { return params_; }

 private:
  ChainParams params_;
};

/// The chain as scene files spell it ("system": {"type": ...}).
const SystemType& chainSystemType();

}  // namespace a3
