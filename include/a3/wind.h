#pragma once
// A gentle, reproducible breeze.

#include <array>
#include <cstdint>
#include <vector>

#include "a3/effect.h"

namespace a3 {

struct WindParams {
  Eigen::Vector3d direction = Eigen::Vector3d(0, 0, 1);  ///< mean direction (normalized)
  double speed = 2.0;         ///< mean wind speed
  double gust = 0.8;          ///< amplitude of the gusts, in units of speed
  double coefficient = 0.5;   ///< c in the force law: force per (area × speed)
  std::uint32_t seed = 1;     ///< picks the gusts' phases, frequencies and directions
};

/// Air moving with velocity w(t) = speed dir + gust Σ_k sin(ω_k t + φ_k) e_k (three smooth
/// sinusoids whose ω_k, φ_k, e_k come from the seed, so runs are reproducible).
///
/// On a surface (the cloth's triangles) each triangle of area A, unit normal n and mean
/// vertex velocity v̄ feels F = c ((w - v̄)·n) n A, shared equally by its three vertices: only
/// the air's normal component pushes, and a triangle edge-on to the wind feels nothing.
/// Without a surface each particle feels F_i = c (w - v_i) (a drag towards the air's motion).
class Wind final : public Effect {
 public:
  Wind(const WindParams& params, std::vector<Eigen::Vector3i> triangles);
  std::string_view name() const override { return "wind"; }
  void addForces(ConstPoints x, ConstPoints v, double t, Points f) const override;

  /// The air velocity w(t).
  Eigen::Vector3d velocity(double t) const;
  const WindParams& params() const { return params_; }

 private:
  WindParams params_;
  std::vector<Eigen::Vector3i> triangles_;
  std::array<Eigen::Vector3d, 3> gustDirections_;
  std::array<double, 3> gustFrequencies_;
  std::array<double, 3> gustPhases_;
};

}  // namespace a3
