#pragma once
// The baseline the spring kernel is measured against: one plain loop over an array of
// {i, j, rest, k} structs, scattering into f (what a first implementation writes).

#include <cmath>
#include <vector>

#include "forces/springs.h"

namespace a3::bench {

class ScalarSprings {
 public:
  explicit ScalarSprings(const Springs& s) {
    for (int k = 0; k < s.size(); ++k)
      springs_.push_back({s.first(k), s.second(k), s.restLength(k), s.stiffness(k)});
  }
  int size() const { return static_cast<int>(springs_.size()); }

  /// f = Σ spring forces, F_i = -k (1 - r/|d|) d, F_j = -F_i, for positions px (3 per particle).
  void forces(const double* px, double* pf, int particles) const {
    std::fill(pf, pf + 3 * particles, 0.0);
    for (const Spring& s : springs_) {
      const double dx = px[3 * s.i] - px[3 * s.j];
      const double dy = px[3 * s.i + 1] - px[3 * s.j + 1];
      const double dz = px[3 * s.i + 2] - px[3 * s.j + 2];
      const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double c = -s.k * (1.0 - (len > 1e-12 ? s.rest / len : 0.0));
      pf[3 * s.i] += c * dx;
      pf[3 * s.i + 1] += c * dy;
      pf[3 * s.i + 2] += c * dz;
      pf[3 * s.j] -= c * dx;
      pf[3 * s.j + 1] -= c * dy;
      pf[3 * s.j + 2] -= c * dz;
    }
  }

 private:
  struct Spring {
    int i, j;
    double rest, k;
  };
  std::vector<Spring> springs_;
};

}  // namespace a3::bench
