#pragma once
// The state vector shared by every system and stepper.

#include <Eigen/Core>

namespace a3 {

/// A system's state: flat, double precision; only its length differs between systems.
using State = Eigen::VectorXd;

/// A 3×n view of particle data (one column per particle).
using Points = Eigen::Map<Eigen::Matrix3Xd>;
using ConstPoints = Eigen::Map<const Eigen::Matrix3Xd>;

// Second-order systems store X = [x_0 … x_{n-1} | v_0 … v_{n-1}]: positions, then velocities.
inline Eigen::Index secondOrderCount(const State& X) { return X.size() / 6; }

inline ConstPoints positions(const State& X) {
  return ConstPoints(X.data(), 3, secondOrderCount(X));
}
inline ConstPoints velocities(const State& X) {
  const Eigen::Index n = secondOrderCount(X);
  return ConstPoints(X.data() + 3 * n, 3, n);
}
inline Points positions(State& X) { return Points(X.data(), 3, secondOrderCount(X)); }
inline Points velocities(State& X) {
  const Eigen::Index n = secondOrderCount(X);
  return Points(X.data() + 3 * n, 3, n);
}

}  // namespace a3
