#pragma once
// A gentle, reproducible breeze.

#include <array>
#include <cstdint>
#include <vector>

#include "a3/effect.h"

namespace a3 {

struct EffectType;

struct WindParams {
  Eigen::Vector3d direction = Eigen::Vector3d(0, 0, 1);  ///< mean direction (normalized)
  double speed = 2.0;                                    ///< mean wind speed
  double gust = 0.8;         ///< the three gusts' amplitudes together, in units of speed
  double coefficient = 0.5;  ///< c_n: pressure, force per (area × normal speed)
  double friction = 0.05;    ///< c_t: skin friction, force per (area × tangential speed)
  std::uint32_t seed = 1;    ///< picks the gusts' phases, frequencies and directions
};

/// Air moving with velocity w(t) = speed (dir + (gust / 3) Σ_k sin(ω_k t + φ_k) e_k): three
/// smooth sinusoids of amplitude gust / 3 each (so together at most gust, relative to the mean
/// wind) whose ω_k, φ_k and unit directions e_k come from the seed, so runs are reproducible.
///
/// On a surface (the cloth's triangles) each triangle of area A, unit normal n and mean
/// vertex velocity v̄ feels, with u = w - v̄ the air's velocity relative to it,
///   F = A (c_n (u·n) n + c_t (u - (u·n) n)),
/// shared equally by its three vertices: pressure on the normal component and a weaker skin
/// friction along the surface (which is what makes a flag stream out instead of hanging
/// edge-on). Without a surface each particle feels F_i = c_n (w - v_i).
class Wind final : public Effect {
 public:
  Wind(const WindParams& params, std::vector<Eigen::Vector3i> triangles);
  std::string_view name() const override { return "wind"; }
  void addForces(ConstPoints x, ConstPoints v, double t, Points f) const override;

  /// With F = C (w - v), C symmetric positive semidefinite (c I per particle, or per triangle
  /// A (c_n n nᵀ + c_t (I - n nᵀ)) on the mean velocity), the power F·v = (w - v)ᵀ C v is at
  /// most wᵀ C w / 4 (at v = w / 2) ≤ λ_max(C) |w|² / 4.
  double powerBound(ConstPoints x, double t) const override;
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

/// Wind as scene files spell it ({"type": "wind", "speed": 2, …}).
const EffectType& windEffectType();

}  // namespace a3
