// Per-step energy factors of the explicit steppers on the linear oscillator, against theory.

#include <gtest/gtest.h>

#include <cmath>

#include "a3/stepper_registry.h"
#include "oscillator.h"

namespace a3 {
namespace {

struct EnergyCase {
  char letter;
  double (*factor)(double z);  // exact energy ratio per step for z = hω
};

class EnergyFactor : public ::testing::TestWithParam<EnergyCase> {};

TEST_P(EnergyFactor, EveryStepMatchesTheory) {
  const EnergyCase c = GetParam();
  const double k = 25.0, m = 0.5;
  const double w = std::sqrt(k / m);
  for (double z : {0.01, 0.1, 0.5, 1.0}) {
    auto sys = testing::makeOscillator(k, m, 0.3, -0.7);
    auto stepper = findStepper(c.letter)->make();
    const double h = z / w;
    for (int s = 0; s < 20; ++s) {
      const double before = sys->energy(sys->state(), sys->time());
      stepper->takeStep(*sys, h);
      const double ratio = sys->energy(sys->state(), sys->time()) / before;
      ASSERT_NEAR(ratio / c.factor(z), 1.0, 1e-10) << "hω = " << z << ", step " << s;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Explicit, EnergyFactor,
    ::testing::Values(
        EnergyCase{'e', [](double z) { return 1 + z * z; }},
        EnergyCase{'t', [](double z) { return 1 + std::pow(z, 4) / 4; }},
        EnergyCase{'r', [](double z) { return 1 - std::pow(z, 6) / 72 + std::pow(z, 8) / 576; }}),
    [](const auto& info) { return std::string(1, info.param.letter); });

}  // namespace
}  // namespace a3
