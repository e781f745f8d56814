#pragma once
// The cloth the speed benchmarks use: the default cloth at any n, always weighing 1.

#include <memory>

#include "systems/cloth_system.h"

namespace a3::bench {

/// An n×n default cloth whose particles share a total mass of 1 (m = 1 / n²).
inline std::unique_ptr<ClothSystem> unitCloth(int n) {
  ClothParams p = ClothParams::classic();
  p.n = n;
  p.mass = 1.0;
  return std::make_unique<ClothSystem>(p);
}

}  // namespace a3::bench
