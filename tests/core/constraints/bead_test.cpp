// Witkin's bead on a circular wire against the pendulum it is: the period at small and large
// amplitude, the constraint force along the radius, and energy conserved at the method's order.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "a3/stepper_registry.h"
#include "constraints/rigid_constraints.h"
#include "systems/constrained_systems.h"

namespace a3 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A vertical wire in a plane that is not a coordinate plane, off the origin, of radius R: the
// bead is a pendulum of length R.
BeadParams bead(double amplitude) {
  BeadParams p;
  p.radius = 0.75;
  p.centre = Eigen::Vector3d(0.3, 1.2, -0.4);
  p.normal = Eigen::Vector3d(1, 0, 1);
  p.startAngle = amplitude;
  p.mass = 0.6;
  p.gravity = 9.8;
  p.drag = 0.0;
  p.drift = DriftControl{0.0, 0.0, false};  // Witkin's force alone
  return p;
}

// The unit vector of the wire's plane along which s = R sin θ is measured.
Eigen::Vector3d sideways(const BeadParams& p) {
  return (beadPosition(p, kPi / 2) - p.centre).normalized();
}

// Times at which s(t) = (x - c)·e crosses 0 from below, each found on the cubic Hermite
// interpolant of s and s' = v·e over the step that brackets it (error O(h⁴)).
std::vector<double> upwardCrossings(MechanicalSystem& s, const BeadParams& p, char letter, double h,
                                    double T) {
  const Eigen::Vector3d e = sideways(p);
  auto stepper = findStepper(letter)->make();
  auto sample = [&](double& pos, double& rate) {
    pos = (positions(s.state()).col(0) - p.centre).dot(e);
    rate = velocities(s.state()).col(0).dot(e);
  };
  std::vector<double> out;
  double s0 = 0, d0 = 0, s1 = 0, d1 = 0;
  sample(s0, d0);
  const long n = std::lround(T / h);
  for (long k = 0; k < n; ++k) {
    const double t0 = s.time();
    stepper->takeStep(s, h);
    sample(s1, d1);
    if (s0 < 0 && s1 >= 0) {
      // H(u) = h00 s0 + h10 h d0 + h01 s1 + h11 h d1 on u ∈ [0, 1]; Newton from the secant root.
      auto H = [&](double u, double& dH) {
        const double u2 = u * u, u3 = u2 * u;
        dH = (6 * u2 - 6 * u) * s0 + (3 * u2 - 4 * u + 1) * h * d0 + (-6 * u2 + 6 * u) * s1 +
             (3 * u2 - 2 * u) * h * d1;
        return (2 * u3 - 3 * u2 + 1) * s0 + (u3 - 2 * u2 + u) * h * d0 + (-2 * u3 + 3 * u2) * s1 +
               (u3 - u2) * h * d1;
      };
      double u = s0 / (s0 - s1);
      for (int it = 0; it < 20; ++it) {
        double dH = 0;
        const double value = H(u, dH);
        u -= value / dH;
      }
      out.push_back(t0 + u * h);
    }
    s0 = s1;
    d0 = d1;
  }
  return out;
}

// The mean period over every full swing measured in T seconds.
double measuredPeriod(double amplitude, double h, double T) {
  const BeadParams p = bead(amplitude);
  auto s = makeBead(p);
  const std::vector<double> t = upwardCrossings(*s, p, 'r', h, T);
  EXPECT_GE(t.size(), 3u);
  return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

TEST(Bead, SmallAmplitudePeriodIsTwoPiSqrtROverG) {
  const BeadParams p = bead(1e-3);
  // T = 2π sqrt(R/g) (1 + θ₀²/16 + …): the amplitude's share is 6e-8 at θ₀ = 1e-3.
  const double expected = 2 * kPi * std::sqrt(p.radius / p.gravity);
  const double T = measuredPeriod(p.startAngle, 1e-3, 12.0);
  std::printf("small amplitude: period %.12f s, 2 pi sqrt(R/g) = %.12f s, relative %.2e\n", T,
              expected, T / expected - 1);
  EXPECT_NEAR(T / expected, 1.0, 1e-6);
}

class BeadAmplitude : public ::testing::TestWithParam<double> {};

TEST_P(BeadAmplitude, PeriodIsTheEllipticIntegral) {
  const double theta0 = GetParam();
  const BeadParams p = bead(theta0);
  // T(θ₀) = 4 sqrt(R/g) K(sin(θ₀/2)), K the complete elliptic integral of the first kind.
  const double expected =
      4 * std::sqrt(p.radius / p.gravity) * std::comp_ellint_1(std::sin(theta0 / 2));
  const double T = measuredPeriod(theta0, 1e-3, 16.0);
  std::printf(
      "amplitude %.2f rad: period %.12f s, 4 sqrt(R/g) K(sin(theta0/2)) = %.12f s, "
      "relative %.2e\n",
      theta0, T, expected, T / expected - 1);
  EXPECT_NEAR(T / expected, 1.0, 1e-6);
  // ... and not the small-amplitude period (the test can tell them apart).
  EXPECT_GT(std::abs(T / (2 * kPi * std::sqrt(p.radius / p.gravity)) - 1), 1e-2);
}

INSTANTIATE_TEST_SUITE_P(Amplitudes, BeadAmplitude, ::testing::Values(0.5, 1.0, 2.0, 3.0));

TEST(Bead, ConstraintForceIsCentripetalPlusGravityAlongTheRadius) {
  BeadParams p = bead(2.5);
  p.drag = 0.3;  // tangential: the normal force keeps its form
  // On the wire (to 1e-13), where the relation holds exactly, rather than drifted off it.
  p.drift.project = true;
  auto s = makeBead(p);
  auto rk4 = findStepper('r')->make();
  const Eigen::Vector3d n = p.normal.normalized(), down(0, -1, 0);
  State f;
  double worst = 0.0;
  for (int k = 0; k < 4000; ++k) {
    rk4->takeStep(*s, 1e-3);
    s->projectState(1e-3);
    const ConstPoints x = positions(s->state()), v = velocities(s->state());
    s->evalF(s->state(), s->time(), f);
    Eigen::Matrix3Xd fc = Eigen::Matrix3Xd::Zero(3, 1);
    s->rigidConstraints().addConstraintForces(Points(fc.data(), 3, 1));
    // F = -m (g cos θ + v²/R) d/R with d = x - c, cos θ = d·down / R.
    const Eigen::Vector3d d = x.col(0) - p.centre;
    const double cosTheta = d.dot(down) / p.radius;
    const double magnitude = p.mass * (p.gravity * cosTheta + v.col(0).squaredNorm() / p.radius);
    const Eigen::Vector3d expected = -magnitude * d / p.radius;
    const double error = (fc.col(0) - expected).norm() / (p.mass * p.gravity);
    worst = std::max(worst, error);
    ASSERT_LT(error, 1e-11) << "step " << k << ": force " << fc.col(0).transpose() << ", expected "
                            << expected.transpose();
    ASSERT_LT(std::abs(fc.col(0).dot(n)), 1e-11 * p.mass * p.gravity);
  }
  std::printf("constraint force: worst |F - m (g cos theta + v^2/R)| / (m g) = %.2e\n", worst);
}

// max over [0, T] of |E(t) - E(0)| for the bead at amplitude 2 rad, no drag, no drift control.
double energyError(char letter, double h, double T) {
  const BeadParams p = bead(2.0);
  auto s = makeBead(p);
  auto stepper = findStepper(letter)->make();
  const double e0 = s->energy(s->state(), 0.0);
  double worst = 0.0;
  const long n = std::lround(T / h);
  for (long k = 0; k < n; ++k) {
    stepper->takeStep(*s, h);
    worst = std::max(worst, std::abs(s->energy(s->state(), s->time()) - e0));
  }
  return worst;
}

struct EnergyOrderCase {
  char letter;
  int order;
  double h;  // the coarse step of the pair
};

class BeadEnergy : public ::testing::TestWithParam<EnergyOrderCase> {};

TEST_P(BeadEnergy, ErrorShrinksAtTheMethodsOrder) {
  const EnergyOrderCase c = GetParam();
  const double T = 3.0;
  const double coarse = energyError(c.letter, c.h, T), fine = energyError(c.letter, c.h / 2, T);
  const double ratio = coarse / fine;
  std::printf("energy error of %c: %.3g at h = %g, %.3g at h = %g, ratio %.2f (2^%d = %d)\n",
              c.letter, coarse, c.h, fine, c.h / 2, ratio, c.order, 1 << c.order);
  EXPECT_NEAR(std::log2(ratio), c.order, 0.15);
}

INSTANTIATE_TEST_SUITE_P(Explicit, BeadEnergy,
                         ::testing::Values(EnergyOrderCase{'e', 1, 1e-4},
                                           EnergyOrderCase{'t', 2, 4e-3},
                                           EnergyOrderCase{'r', 4, 2e-2}),
                         [](const auto& info) { return std::string(1, info.param.letter); });

}  // namespace
}  // namespace a3
