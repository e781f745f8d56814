#pragma once
// A direction given at any scale, normalised without overflow or underflow.

#include <Eigen/Core>
#include <cmath>

namespace a3 {

/// Whether v is finite and not zero: a vector that has a direction.
inline bool hasDirection(const Eigen::Vector3d& v) {
  const double largest = v.cwiseAbs().maxCoeff();
  return largest > 0.0 && std::isfinite(largest);
}

/// v / |v|, with v first divided by its largest component: |v|² of [0, 1e-200, 0] underflows
/// to 0 and of [1e200, 0, 0] overflows to infinity, while v / max |v_k| has a norm in [1, √3].
/// The zero vector for a v without a direction (as Eigen's normalized() gives for zero).
inline Eigen::Vector3d unitVector(const Eigen::Vector3d& v) {
  if (!hasDirection(v)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d scaled = v / v.cwiseAbs().maxCoeff();
  return scaled / scaled.norm();
}

}  // namespace a3
