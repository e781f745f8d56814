#include "system/divergence.h"

#include <cmath>
#include <cstdio>

#include "a3/particle_system.h"

namespace a3 {

std::optional<std::string> findDivergence(const State& X, double bound) {
  // |X_k| <= bound is false for NaN as well as for huge values: one comparison per entry.
  for (Eigen::Index k = 0; k < X.size(); ++k) {
    if (std::abs(X[k]) <= bound) continue;
    if (!std::isfinite(X[k])) return std::string("the state is not finite (NaN or inf)");
    char buf[96];
    std::snprintf(buf, sizeof buf, "a state entry reached %.3g (bound %.3g)", X[k], bound);
    return std::string(buf);
  }
  return std::nullopt;
}

std::optional<std::string> ParticleSystem::findDivergence(const State& X) const {
  return a3::findDivergence(X);
}

}  // namespace a3
