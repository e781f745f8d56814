#pragma once

#include <array>
#include <optional>
#include <vector>

#include "a3/mechanical_system.h"

namespace a3 {

/// How the cloth starts: flat in the x–z plane (it falls and swings down) or hanging in x–y.
enum class ClothPlane { kHorizontal, kVertical };

struct ClothParams {
  int n = 15;                 ///< an n×n grid of particles, n >= 2
  double width = 2.0;         ///< side length of the square; spacing = width / (n - 1)
  double mass = 1.0 / 225.0;  ///< per particle (the default cloth weighs 1)
  double kStructural = 40.0;
  double kShear = 20.0;
  double kFlex = 10.0;
  double drag = 0.02;         ///< per particle
  double gravity = 9.8;
  /// Top-left corner of the grid (row 0, column 0).
  Eigen::Vector3d origin = Eigen::Vector3d(-1, 1, 0);
  ClothPlane plane = ClothPlane::kHorizontal;
  double restLengthScale = 1.0;  ///< rest length = scale × initial length (< 1: taut)
  /// Pinned particles as (row, column); nothing given means the two corners of row 0.
  std::optional<std::vector<std::array<int, 2>>> pins;

  /// The pins in effect: the given ones or the two corners of row 0.
  std::vector<std::array<int, 2>> effectivePins() const;
};

/// An n×n mass-spring cloth: structural (2n(n-1)), shear (2(n-1)²) and flex (2n(n-2)) springs
/// whose rest lengths are their initial lengths (times restLengthScale); by default the two
/// corners of row 0 are pinned. A spring kind of stiffness 0, zero gravity or zero drag is not
/// created at all.
class ClothSystem final : public MechanicalSystem {
 public:
  explicit ClothSystem(const ClothParams& p = {});

  /// Particle index of grid row i, column j.
  int indexOf(int i, int j) const { return i * params_.n + j; }
  int n() const { return params_.n; }
  const ClothParams& params() const { return params_; }

 private:
  ClothParams params_;
};

}  // namespace a3
