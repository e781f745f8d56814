// StrainLimit::project sweeps the springs (and tethers) in one pass of raw loads that corrects
// only those beyond their limit: the same positions and velocities, bit for bit, as the plain
// Jacobi sweep over every spring and tether, with Chebyshev's acceleration, written out below in
// Eigen as the reference.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "a3/stepper_registry.h"
#include "forces/springs.h"
#include "projections/strain_limit.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

// The sweep over every limited spring and then every tether, as StrainLimit documents it.
void referenceProject(const Springs& springs, const StrainLimit& tethers, const Eigen::VectorXd& w,
                      const StrainLimitParams& p, Points x, Points v, double h) {
  std::vector<int> is, js;
  std::vector<double> limit, wi, wj;
  for (int s = 0; s < springs.size(); ++s) {
    const SpringKind kind = springs.kind(s);
    if (kind != SpringKind::kStructural && !(p.shear && kind == SpringKind::kShear)) continue;
    const int a = springs.first(s), b = springs.second(s);
    if (w[a] + w[b] == 0 || !(springs.restLength(s) > 0)) continue;
    is.push_back(a);
    js.push_back(b);
    limit.push_back((1.0 + p.max) * springs.restLength(s));
    wi.push_back(w[a] / (w[a] + w[b]));
    wj.push_back(w[b] / (w[a] + w[b]));
  }
  for (int k = 0; k < tethers.tethers(); ++k) {  // the particle moves, the pin does not
    is.push_back(tethers.tether(k).particle);
    js.push_back(tethers.tether(k).pin);
    limit.push_back((1.0 + p.max) * tethers.tether(k).length);
    wi.push_back(1.0);
    wj.push_back(0.0);
  }
  const Eigen::Matrix3Xd start = x;
  Eigen::Matrix3Xd delta(3, x.cols()), previous = x;
  Eigen::VectorXd count(x.cols());
  double omega = 1.0;
  for (int sweep = 0; sweep < p.iterations; ++sweep) {
    delta.setZero();
    count.setZero();
    bool beyond = false;
    for (size_t s = 0; s < is.size(); ++s) {
      const Eigen::Vector3d d = x.col(is[s]) - x.col(js[s]);
      const double len2 = d.squaredNorm();
      if (len2 <= limit[s] * limit[s]) continue;
      const double len = std::sqrt(len2);
      const Eigen::Vector3d excess = (len - limit[s]) / len * d;
      // |excess| = |d| - L.
      const double pa = wi[s] * (len - limit[s]), pb = wj[s] * (len - limit[s]);
      delta.col(is[s]) -= pa * wi[s] * excess;
      delta.col(js[s]) += pb * wj[s] * excess;
      count[is[s]] += pa;
      count[js[s]] += pb;
      beyond = beyond || len > (1.0 + p.tolerance) * limit[s];
    }
    // Chebyshev: x_{k+1} = x_{k-1} + ω (x̂ - x_{k-1}) from the sweep after kChebyshevDelay on,
    // where x̂ is the plain sweep's; a coordinate it leaves where it was before stays there.
    Eigen::Matrix3Xd plain = x;
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      if (count[i] > 0) plain.col(i) += delta.col(i) / count[i];
    if (p.chebyshev > 0 && sweep >= StrainLimit::kChebyshevDelay) {
      const double rho2 = p.chebyshev * p.chebyshev;
      omega =
          sweep == StrainLimit::kChebyshevDelay ? 2.0 / (2.0 - rho2) : 4.0 / (4.0 - rho2 * omega);
      for (Eigen::Index k = 0; k < x.size(); ++k)
        if (plain(k) != previous(k)) plain(k) = previous(k) + omega * (plain(k) - previous(k));
    }
    previous = x;
    x = plain;
    if (!beyond) break;
  }
  if (h > 0) v += (x - start) / h;
}

// The default cloth (15 x 15, limited to 5% strain, by the sweeps alone) with Chebyshev's
// acceleration at the given ρ: its default, and 0 for the plain sweeps.
class StrainLimitSweep : public ::testing::TestWithParam<double> {};

TEST_P(StrainLimitSweep, SameBitsAsTheSweepOverEverySpring) {
  ClothParams params;
  params.strainLimit->exact = false;
  params.strainLimit->chebyshev = GetParam();
  ClothSystem cloth(params);
  const StrainLimit* limit = cloth.findProjection<StrainLimit>();
  ASSERT_NE(limit, nullptr);
  ASSERT_GT(limit->tethers(), 0);
  const Springs& springs = *cloth.find<Springs>();
  auto stepper = findStepper('r')->make();
  int projected = 0, accelerated = 0;
  // A falling cloth stretched beyond its limit by large unprojected steps, at many states.
  for (int step = 0; step < 60; ++step) {
    stepper->takeStep(cloth, 0.01);
    for (double h : {0.0, 0.01}) {
      State ours = cloth.state(), reference = cloth.state();
      limit->project(positions(ours), velocities(ours), ConstPoints(nullptr, 3, 0), cloth.time(),
                     h);
      accelerated += StrainLimit::lastStats().sweeps > StrainLimit::kChebyshevDelay + 1;
      referenceProject(springs, *limit, cloth.inverseMasses(), *params.strainLimit,
                       positions(reference), velocities(reference), h);
      ASSERT_TRUE(ours == reference) << "step " << step << ", h " << h;
      projected += !(ours == cloth.state());
    }
    if (step % 3 == 0) cloth.projectState(0.01);
  }
  EXPECT_GT(projected, 20) << "states the limit changed";
  EXPECT_GT(accelerated, 20) << "projections that went on past the plain sweeps";
}

INSTANTIATE_TEST_SUITE_P(Chebyshev, StrainLimitSweep,
                         ::testing::Values(StrainLimitParams{}.chebyshev, 0.0));

}  // namespace
}  // namespace a3
