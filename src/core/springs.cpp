#include "a3/springs.h"

#include <algorithm>
#include <cmath>

namespace a3 {

namespace {
// Below this length (relative to nothing: scenes are unit-sized) a spring has no direction.
constexpr double kTinyLength = 1e-12;
}  // namespace

int Springs::add(int i, int j, double restLength, double stiffness, SpringKind kind) {
  i_.push_back(i);
  j_.push_back(j);
  rest_.push_back(restLength);
  k_.push_back(stiffness);
  kind_.push_back(kind);
  return size() - 1;
}

int Springs::count(SpringKind kind) const {
  return static_cast<int>(std::count(kind_.begin(), kind_.end(), kind));
}

void Springs::addForces(ConstPoints x, ConstPoints, double, Points f) const {
  const int m = size();
  const double* px = x.data();
  double* pf = f.data();
  for (int s = 0; s < m; ++s) {
    const int a = 3 * i_[s];
    const int b = 3 * j_[s];
    const double dx = px[a] - px[b];
    const double dy = px[a + 1] - px[b + 1];
    const double dz = px[a + 2] - px[b + 2];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double restOverLen = len > kTinyLength ? rest_[s] / len : 0.0;
    // F_i = -k (|d| - r) d/|d| = -k (1 - r/|d|) d
    const double c = -k_[s] * (1.0 - restOverLen);
    pf[a] += c * dx;
    pf[a + 1] += c * dy;
    pf[a + 2] += c * dz;
    pf[b] -= c * dx;
    pf[b + 1] -= c * dy;
    pf[b + 2] -= c * dz;
  }
}

double Springs::potentialEnergy(ConstPoints x, double) const {
  double u = 0.0;
  for (int s = 0; s < size(); ++s) {
    const double stretch = (x.col(i_[s]) - x.col(j_[s])).norm() - rest_[s];
    u += 0.5 * k_[s] * stretch * stretch;
  }
  return u;
}

}  // namespace a3
