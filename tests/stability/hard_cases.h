#pragma once
// Fixtures of the stability suite: the stiff cloth and measurements on a cloth's state.

#include <algorithm>
#include <memory>

#include "forces/springs.h"
#include "systems/cloth_system.h"

namespace a3::testing {

/// The default cloth with every spring constant multiplied by `factor` (100: the stiff cloth).
inline ClothParams stiffClothParams(double factor = 100.0) {
  ClothParams p = ClothParams::classic();
  p.kStructural *= factor;
  p.kShear *= factor;
  p.kFlex *= factor;
  return p;
}

/// max over springs of (|x_i - x_j| - r) / r: the largest relative stretch (0 at rest length).
inline double maxStrain(const MechanicalSystem& sys, const State& X) {
  const Springs* s = sys.find<Springs>();
  const ConstPoints x = positions(X);
  double worst = 0.0;
  for (int k = 0; k < s->size(); ++k) {
    if (s->restLength(k) <= 0.0) continue;
    const double len = (x.col(s->first(k)) - x.col(s->second(k))).norm();
    worst = std::max(worst, (len - s->restLength(k)) / s->restLength(k));
  }
  return worst;
}

}  // namespace a3::testing
