#pragma once

#include "a3/mechanical_system.h"

namespace a3 {

struct ClothParams {
  int n = 15;                 ///< an n×n grid of particles, n >= 2
  double width = 2.0;         ///< side length of the square; spacing = width / (n - 1)
  double mass = 1.0 / 225.0;  ///< per particle (the default cloth weighs 1)
  double kStructural = 40.0;
  double kShear = 20.0;
  double kFlex = 10.0;
  double drag = 0.02;         ///< per particle
  double gravity = 9.8;
  /// Top-left corner of the grid; the cloth starts flat in the x–z plane (it falls and hangs).
  Eigen::Vector3d origin = Eigen::Vector3d(-1, 1, 0);
};

/// An n×n mass-spring cloth: structural (2n(n-1)), shear (2(n-1)²) and flex (2n(n-2)) springs
/// whose rest lengths are their initial lengths; the two corners of row 0 are pinned.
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
