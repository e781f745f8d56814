// The double pendulum of two rods (Witkin's constraint force on three particles in Cartesian
// coordinates) against an independent formulation: the Lagrangian equations of motion in the
// two angles, integrated by Boost.Odeint's Dormand-Prince 5(4) at a tolerance of 1e-12.

#include <gtest/gtest.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "systems/constrained_systems.h"

namespace a3 {
namespace {

using Angles = std::array<double, 4>;  // θ₁, θ₂, θ₁', θ₂'

// With L = ½ (m₁ + m₂) L₁² θ₁'² + ½ m₂ L₂² θ₂'² + m₂ L₁ L₂ θ₁' θ₂' cos(θ₁ - θ₂)
//          + (m₁ + m₂) g L₁ cos θ₁ + m₂ g L₂ cos θ₂,
// the Euler-Lagrange equations are, with Δ = θ₁ - θ₂,
//   (m₁ + m₂) L₁ θ₁'' + m₂ L₂ cos Δ θ₂'' = -m₂ L₂ θ₂'² sin Δ - (m₁ + m₂) g sin θ₁,
//   L₁ cos Δ θ₁'' + L₂ θ₂''               =  L₁ θ₁'² sin Δ - g sin θ₂,
// solved here for θ₁'', θ₂'' by Cramer's rule.
struct Lagrangian {
  DoublePendulumParams p;
  void operator()(const Angles& q, Angles& dq, double) const {
    const double m1 = p.mass1, m2 = p.mass2, L1 = p.length1, L2 = p.length2, g = p.gravity;
    const double delta = q[0] - q[1], c = std::cos(delta), s = std::sin(delta);
    const double a11 = (m1 + m2) * L1, a12 = m2 * L2 * c, a21 = L1 * c, a22 = L2;
    const double b1 = -m2 * L2 * q[3] * q[3] * s - (m1 + m2) * g * std::sin(q[0]);
    const double b2 = L1 * q[2] * q[2] * s - g * std::sin(q[1]);
    const double det = a11 * a22 - a12 * a21;
    dq[0] = q[2];
    dq[1] = q[3];
    dq[2] = (b1 * a22 - a12 * b2) / det;
    dq[3] = (a11 * b2 - a21 * b1) / det;
  }
};

// The bobs' positions of angles q: x₁ = anchor + L₁ (sin θ₁, -cos θ₁, 0), x₂ = x₁ + L₂ (…θ₂…).
std::array<Eigen::Vector3d, 2> bobs(const DoublePendulumParams& p, const Angles& q) {
  const Eigen::Vector3d x1 =
      p.anchor + p.length1 * Eigen::Vector3d(std::sin(q[0]), -std::cos(q[0]), 0);
  return {x1, x1 + p.length2 * Eigen::Vector3d(std::sin(q[1]), -std::cos(q[1]), 0)};
}

DoublePendulumParams pendulum(bool project) {
  DoublePendulumParams p;
  p.anchor = Eigen::Vector3d(0.2, 1.5, -0.1);
  p.length1 = 0.8;
  p.length2 = 0.55;
  p.mass1 = 1.3;
  p.mass2 = 0.7;
  p.angle1 = 2.0;  // far from small oscillations
  p.angle2 = -0.6;
  p.gravity = 9.8;
  p.drag = 0.0;
  p.drift = DriftControl{0.0, 0.0, project};
  return p;
}

// max over samples every 0.01 s of [0, 2] of the bobs' distance from the reference.
double worstDistance(const DoublePendulumParams& p, char letter, double h) {
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_dense_output(1e-12, 1e-12, odeint::runge_kutta_dopri5<Angles>());
  Angles q = {p.angle1, p.angle2, 0.0, 0.0};
  const Lagrangian f{p};
  std::vector<Angles> reference;
  const int samples = 200;
  odeint::integrate_const(stepper, f, q, 0.0, 2.0, 0.01,
                          [&](const Angles& state, double) { reference.push_back(state); });
  EXPECT_EQ(reference.size(), std::size_t(samples + 1));

  auto owned = makeDoublePendulum(p);
  MechanicalSystem& s = *owned;
  Simulation sim(std::move(owned), findStepper(letter)->make(), h);
  sim.system().projectState();
  const long perSample = std::lround(0.01 / h);
  double worst = 0.0;
  for (int k = 0; k <= samples && k < int(reference.size()); ++k) {
    if (k > 0) {
      EXPECT_EQ(sim.advance(perSample), perSample) << sim.divergence().value_or("");
    }
    const std::array<Eigen::Vector3d, 2> x = bobs(p, reference[k]);
    const ConstPoints a3x = positions(s.state());
    worst = std::max({worst, (a3x.col(1) - x[0]).norm(), (a3x.col(2) - x[1]).norm()});
  }
  return worst;
}

TEST(DoublePendulum, AgreesWithTheAngleFormulationOverTwoSeconds) {
  const double worst = worstDistance(pendulum(false), 'r', 1e-4);
  std::printf("RK4, h = 1e-4, no drift control: worst distance from the reference %.2e m\n", worst);
  EXPECT_LT(worst, 1e-7);
}

TEST(DoublePendulum, AgreesWithTheAngleFormulationWithProjection) {
  const double worst = worstDistance(pendulum(true), 'r', 1e-3);
  std::printf("RK4, h = 1e-3, projection: worst distance from the reference %.2e m\n", worst);
  EXPECT_LT(worst, 1e-7);
}

TEST(DoublePendulum, TheReferenceCanTellAWrongPendulumApart) {
  // A bob 1% heavier moves the trajectory by far more than the tolerance within 2 s.
  DoublePendulumParams wrong = pendulum(false);
  wrong.mass2 *= 1.01;
  auto owned = makeDoublePendulum(wrong);
  MechanicalSystem& s = *owned;
  Simulation sim(std::move(owned), findStepper('r')->make(), 1e-3);
  ASSERT_EQ(sim.advance(2000), 2000);
  namespace odeint = boost::numeric::odeint;
  const DoublePendulumParams p = pendulum(false);
  Angles q = {p.angle1, p.angle2, 0.0, 0.0};
  odeint::integrate_adaptive(
      odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<Angles>()), Lagrangian{p}, q,
      0.0, 2.0, 1e-3);
  EXPECT_GT((positions(s.state()).col(2) - bobs(p, q)[1]).norm(), 1e-4);
}

}  // namespace
}  // namespace a3
