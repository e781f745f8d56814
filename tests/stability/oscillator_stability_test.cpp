// Stability on the linear oscillator, against theory: the exact per-step energy factors and
// stability limits of implicit Euler, symplectic Euler and RK4.

#include <gtest/gtest.h>

#include <cmath>

#include "../core/oscillator.h"
#include "a3/stepper_registry.h"
#include "steppers/implicit_euler.h"

namespace a3 {
namespace {

constexpr double kK = 25.0, kM = 0.5;  // ω = sqrt(50)

double omega() { return std::sqrt(kK / kM); }

struct Bob {
  double x, v;
};
Bob bob(const MechanicalSystem& sys) {
  return {positions(sys.state())(0, 1), velocities(sys.state())(0, 1)};
}

TEST(ImplicitEulerOscillator, EnergyFactorIsOneOverOnePlusHOmegaSquared) {
  const double w = omega();
  for (double z : {0.01, 0.1, 0.5, 1.0, 2.0, 10.0}) {
    auto sys = testing::makeOscillator(kK, kM, 0.3, -0.7);
    auto stepper = findStepper('i')->make();
    // No absolute floor on the CG residual: the energy falls by up to 1e4 per step here.
    dynamic_cast<ImplicitEuler&>(*stepper).setTolerance(1e-9, 0.0);
    for (int s = 0; s < 20; ++s) {
      const double before = sys->energy(sys->state(), sys->time());
      stepper->takeStep(*sys, z / w);
      sys->projectState();
      const double ratio = sys->energy(sys->state(), sys->time()) / before;
      // Backward Euler on x'' = -ω² x: the amplification matrix is (I - hA)⁻¹, |λ|² = 1/(1+z²).
      ASSERT_NEAR(ratio * (1 + z * z), 1.0, 1e-10) << "hω = " << z << ", step " << s;
      ASSERT_TRUE(stepper->lastStep().converged) << stepper->lastStep().message();
    }
  }
}

// E_h = ½(v² + ω²x² - ω² h v x), the modified energy that symplectic Euler conserves exactly.
double modifiedEnergy(Bob b, double w, double h) {
  return 0.5 * (b.v * b.v + w * w * b.x * b.x - w * w * h * b.v * b.x);
}

TEST(SymplecticEulerOscillator, ModifiedEnergyIsConservedToRoundOff) {
  const double w = omega();
  for (double z : {0.01, 0.1, 1.0, 1.5, 1.98}) {
    auto sys = testing::makeOscillator(kK, kM, 0.3, -0.7);
    auto stepper = findStepper('v')->make();
    const double h = z / w;
    const double e0 = modifiedEnergy(bob(*sys), w, h);
    for (int s = 0; s < 2000; ++s) {
      stepper->takeStep(*sys, h);
      sys->projectState();
      ASSERT_NEAR(modifiedEnergy(bob(*sys), w, h) / e0, 1.0, 1e-12) << "hω = " << z;
    }
  }
}

TEST(SymplecticEulerOscillator, BoundedAtHOmega198) {
  const double w = omega(), z = 1.98, h = z / w;
  auto sys = testing::makeOscillator(kK, kM, 0.3, -0.7);
  auto stepper = findStepper('v')->make();
  // E_h = ½ [x v] Q [x v]ᵀ with Q = [[ω², -ω²h/2], [-ω²h/2, 1]], positive definite for hω < 2:
  // x² + v² <= 2 E_h / λ_min(Q) on the whole orbit.
  const double tr = w * w + 1, det = w * w - 0.25 * w * w * w * w * h * h;
  const double lambdaMin = 0.5 * (tr - std::sqrt(tr * tr - 4 * det));
  ASSERT_GT(lambdaMin, 0.0);
  const double bound = 2 * modifiedEnergy(bob(*sys), w, h) / lambdaMin;
  for (int s = 0; s < 100000; ++s) {
    stepper->takeStep(*sys, h);
    const Bob b = bob(*sys);
    ASSERT_LE(b.x * b.x + b.v * b.v, bound * (1 + 1e-9)) << "step " << s;
  }
}

TEST(SymplecticEulerOscillator, GrowsAtHOmega202AtTheRateTheoryGives) {
  const double w = omega(), z = 2.02, h = z / w;
  auto sys = testing::makeOscillator(kK, kM, 0.3, -0.7);
  auto stepper = findStepper('v')->make();
  // Amplification matrix [[1 - z², h], [-ω² h, 1]] in (x, v): trace 2 - z², det 1, so for
  // z > 2 its eigenvalues are real with |λ| = (z² - 2 + sqrt((z² - 2)² - 4)) / 2 > 1.
  const double tr = z * z - 2;
  const double lambda = 0.5 * (tr + std::sqrt(tr * tr - 4));
  const double e0 = sys->energy(sys->state(), 0);
  for (int s = 0; s < 60; ++s) stepper->takeStep(*sys, h);
  const double e1 = sys->energy(sys->state(), 0);
  stepper->takeStep(*sys, h);
  const double e2 = sys->energy(sys->state(), 0);
  EXPECT_GT(e1, 1e10 * e0);
  // Once the dominant eigenvector has taken over, each step multiplies the energy by λ².
  EXPECT_NEAR(e2 / e1 / (lambda * lambda), 1.0, 1e-9);
}

// RK4's amplification factor on y' = iωy: R(iz) = 1 - z²/2 + z⁴/24 + i(z - z³/6); its squared
// modulus is the exact per-step energy factor, 1 - z⁶/72 + z⁸/576, which crosses 1 at z = 2√2.
double rk4Factor(double z) { return 1 - std::pow(z, 6) / 72 + std::pow(z, 8) / 576; }

void checkRk4(double z, bool bounded) {
  const double w = omega(), h = z / w;
  auto sys = testing::makeOscillator(kK, kM, 0.3, -0.7);
  auto stepper = findStepper('r')->make();
  const double e0 = sys->energy(sys->state(), 0);
  double e = e0;
  for (int s = 0; s < 200; ++s) {
    stepper->takeStep(*sys, h);
    const double next = sys->energy(sys->state(), 0);
    ASSERT_NEAR(next / e / rk4Factor(z), 1.0, 1e-10) << "hω = " << z << ", step " << s;
    e = next;
  }
  if (bounded) {
    EXPECT_LT(rk4Factor(z), 1.0);
    EXPECT_LT(e, e0);
  } else {
    EXPECT_GT(rk4Factor(z), 1.0);
    EXPECT_GT(e, 1e10 * e0);
  }
}

TEST(RK4Oscillator, BoundedAtHOmega280) { checkRk4(2.80, true); }
TEST(RK4Oscillator, GrowsAtHOmega286) { checkRk4(2.86, false); }

}  // namespace
}  // namespace a3
