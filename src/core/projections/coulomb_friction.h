#pragma once
// Coulomb friction at a contact, for the colliders' projections.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace a3 {

/// Coulomb's law as an impulse: at a contact of unit outward normal n, the projection removed
/// the inward normal velocity Δv_n = max(0, -v·n); friction then takes from the tangential
/// velocity v_t = v - (v·n) n at most μ Δv_n, v_t ← v_t - min(|v_t|, μ Δv_n) v_t / |v_t|.
/// v is the velocity after the normal change. Returns true when friction stopped v_t (static
/// friction, |v_t| ≤ μ Δv_n), whose v then keeps only its outward normal part.
inline bool applyCoulombFriction(Eigen::Vector3d& v, const Eigen::Vector3d& n, double mu,
                                 double dvn) {
  const double vn = v.dot(n);
  const Eigen::Vector3d vt = v - vn * n;
  const double speed = vt.norm();
  const double taken = mu * dvn;
  if (speed <= taken) {
    v = vn * n;
    return true;
  }
  v -= (taken / speed) * vt;
  return false;
}

}  // namespace a3
