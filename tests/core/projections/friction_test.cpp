// Coulomb friction on the floor and the sphere, against the theory of a particle sliding on a
// plane and resting on a slope; and the cloth's triangles kept out of the sphere.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "forces/gravity.h"
#include "projections/collision_geometry.h"
#include "projections/floor_collider.h"
#include "projections/sphere_collider.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
#include "scene_error.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

constexpr double kG = 9.8;

// One particle of mass 1 under gravity g, at x with velocity v, and one collider.
template <class C>
std::unique_ptr<MechanicalSystem> bead(const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                                       std::unique_ptr<C> collider) {
  auto sys = std::make_unique<MechanicalSystem>("bead");
  sys->addParticle(x, 1.0, v);
  sys->addEffect(std::make_unique<Gravity>(sys->masses(), Eigen::Vector3d(0, -kG, 0)));
  sys->addProjection(std::move(collider));
  sys->finalize();
  return sys;
}

Eigen::Vector3d positionOf(const Simulation& sim) { return positions(sim.system().state()).col(0); }
Eigen::Vector3d velocityOf(const Simulation& sim) {
  return velocities(sim.system().state()).col(0);
}

// How far a particle launched along the floor at speed v0 slides before it stops.
double stopDistance(double v0, double mu, double h) {
  const Eigen::Vector3d dir = Eigen::Vector3d(3, 0, 4) / 5;  // not along an axis
  Simulation sim(bead(Eigen::Vector3d(0, -1, 0), v0 * dir, std::make_unique<FloorCollider>(-1, mu)),
                 findStepper('r')->make(), h);
  const long most = static_cast<long>(2 * v0 / (mu * kG) / h) + 10;  // twice the stop time
  long k = 0;
  while (k < most && velocityOf(sim).norm() > 0) {
    EXPECT_TRUE(sim.step());
    ++k;
  }
  EXPECT_EQ(velocityOf(sim).norm(), 0.0) << "still sliding after " << k << " steps";
  return (positionOf(sim) - Eigen::Vector3d(0, -1, 0)).norm();
}

TEST(Friction, ASlidingParticleStopsAfterTheDistanceOfTheTheoryAtFirstOrderInH) {
  // Kinetic friction decelerates it by μ g: it stops after v0² / (2 μ g). The projection takes
  // the step's friction impulse μ g h at its end, so each step slides μ g h² / 2 too far: over
  // the v0 / (μ g h) steps, an error of v0 h / 2, first order.
  const double v0 = 2.0, mu = 0.5;
  const double theory = v0 * v0 / (2 * mu * kG);
  double previous = 0.0;
  for (double h : {0.01, 0.005, 0.0025, 0.00125}) {
    const double error = std::abs(stopDistance(v0, mu, h) - theory);
    EXPECT_LE(error, v0 * h) << "h = " << h;
    if (previous > 0) {
      // Halving h halves the error: log2(e(2h) / e(h)) is the order, 1.
      const double order = std::log2(previous / error);
      EXPECT_NEAR(order, 1.0, 0.15) << "h = " << h;
    }
    previous = error;
  }
}

TEST(Friction, ZeroFrictionIsTheFrictionlessFloorExactly) {
  // Without friction nothing acts along the floor: the slide keeps v0, to the bit.
  const Eigen::Vector3d v0(0.7, 0, -0.3);
  Simulation sim(bead(Eigen::Vector3d(0, -1, 0), v0, std::make_unique<FloorCollider>(-1, 0.0)),
                 findStepper('r')->make(), 0.01);
  for (int k = 0; k < 500; ++k) {
    ASSERT_TRUE(sim.step());
    ASSERT_EQ(velocityOf(sim).x(), v0.x()) << k;
    ASSERT_EQ(velocityOf(sim).y(), 0.0) << k;
    ASSERT_EQ(velocityOf(sim).z(), v0.z()) << k;
  }
  EXPECT_NEAR((positionOf(sim) - Eigen::Vector3d(0, -1, 0) - 5.0 * v0).norm(), 0.0, 1e-12);
}

TEST(Friction, ZeroFrictionIsTheFrictionlessSphereExactly) {
  // The frictionless rule, x ← c + (r + δ) n and v ← v - min(v·n, 0) n, to the bit, for
  // particles scattered inside and around the sphere, with and without a start.
  const Eigen::Vector3d c(0.1, -0.2, 0.3);
  const SphereCollider sphere(c, 0.5, 0.03, 0.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix3Xd x(3, 200), v(3, 200), start(3, 200);
  for (int i = 0; i < 200; ++i) {
    x.col(i) = c + 0.7 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    v.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    start.col(i) = x.col(i) + 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  Eigen::Matrix3Xd xe = x, ve = v;
  const double reach = 0.53;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d d = xe.col(i) - c;
    if (d.squaredNorm() > reach * (1 + 1e-12) * reach * (1 + 1e-12)) continue;
    const Eigen::Vector3d n = d / d.norm();
    if (d.norm() < reach) xe.col(i) = c + reach * n;
    ve.col(i) -= std::min(ve.col(i).dot(n), 0.0) * n;
  }
  for (bool withStart : {false, true}) {
    Eigen::Matrix3Xd xs = x, vs = v;
    sphere.project(Points(xs.data(), 3, 200), Points(vs.data(), 3, 200),
                   ConstPoints(start.data(), 3, withStart ? 200 : 0), 0.0, 0.01);
    EXPECT_EQ(xs, xe);
    EXPECT_EQ(vs, ve);
  }
}

TEST(Friction, NeverAddsKineticEnergyToASlidingParticle) {
  for (double mu : {0.1, 0.5, 2.0}) {
    Simulation sim(bead(Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(3, 0, 1),
                        std::make_unique<FloorCollider>(-1, mu)),
                   findStepper('r')->make(), 0.005);
    double e = 0.5 * velocityOf(sim).squaredNorm();
    const double e0 = e;
    for (int k = 0; k < 1000; ++k) {
      ASSERT_TRUE(sim.step());
      const double next = 0.5 * velocityOf(sim).squaredNorm();
      ASSERT_LE(next, e) << "mu " << mu << " step " << k;
      e = next;
    }
    EXPECT_EQ(e, 0.0) << "mu " << mu << ": it stops (after at most " << e0 << " J)";
  }
}

// A particle at rest on the sphere at polar angle θ from the top: static friction holds it
// where tan θ < μ, and it slides where tan θ > μ, with the acceleration g (sin θ - μ cos θ).
struct OnSphere {
  Eigen::Vector3d start;
  Simulation sim;
};

OnSphere restOnSphere(double theta, double mu, double h) {
  const double reach = 0.5 + 0.03;
  const Eigen::Vector3d c(0, 0, 0);
  const Eigen::Vector3d x =
      c + reach * Eigen::Vector3d(std::sin(theta) * 0.6, std::cos(theta), std::sin(theta) * 0.8);
  return {x, Simulation(bead(x, Eigen::Vector3d::Zero(),
                             std::make_unique<SphereCollider>(c, 0.5, 0.03, mu)),
                        findStepper('r')->make(), h)};
}

TEST(Friction, StaticFrictionHoldsAParticleOnTheSphereBelowTheAngleOfRepose) {
  for (double mu : {0.3, 0.5, 1.0}) {
    const double theta = std::atan(0.8 * mu);
    for (double h : {0.01, 0.002}) {
      OnSphere s = restOnSphere(theta, mu, h);
      double moved = 0.0;
      for (int k = 0; k * h < 4.0; ++k) {
        ASSERT_TRUE(s.sim.step());
        moved = std::max(moved, (positionOf(s.sim) - s.start).norm());
      }
      EXPECT_LT(moved, 1e-12) << "mu " << mu << " h " << h;
      EXPECT_LT(velocityOf(s.sim).norm(), 1e-12) << "mu " << mu << " h " << h;
    }
  }
}

TEST(Friction, AParticleOnTheSphereSlidesBeyondTheAngleOfRepose) {
  for (double mu : {0.3, 0.5, 1.0}) {
    const double theta = std::atan(1.25 * mu);
    const double h = 0.001;
    OnSphere s = restOnSphere(theta, mu, h);
    // Early on it slides along the great circle with a = g (sin θ - μ cos θ); by t = 0.1 s its
    // polar angle has grown by s / r ≤ 0.02 rad, which raises a by at most
    // g (cos θ + μ sin θ) 0.02 (and the normal force changes by v²/r ≤ 0.1 g): within 25%.
    const double a = kG * (std::sin(theta) - mu * std::cos(theta));
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(s.sim.step());
    const double early = (positionOf(s.sim) - s.start).norm();
    EXPECT_NEAR(early, 0.5 * a * 0.01, 0.25 * 0.5 * a * 0.01) << "mu " << mu;
    for (int k = 100; k < 1000; ++k) ASSERT_TRUE(s.sim.step());
    EXPECT_GT((positionOf(s.sim) - s.start).norm(), 0.1) << "mu " << mu << ": a visible slide";
  }
}

TEST(Friction, IsAFieldOfBothCollidersInSceneFiles) {
  const SceneSpec spec = parseScene(
      R"({"system": {"type": "cloth", "n": 4}, "effects": [
          {"type": "sphere", "friction": 0.4}, {"type": "floor", "friction": 0.7}]})",
      "t.json");
  Scene scene = buildScene(spec);
  auto& sys = dynamic_cast<MechanicalSystem&>(*scene.system);
  EXPECT_EQ(sys.findProjection<SphereCollider>()->friction(), 0.4);
  EXPECT_EQ(sys.findProjection<FloorCollider>()->friction(), 0.7);
  EXPECT_EQ(sceneToJson(parseScene(sceneToJson(spec), "p.json")), sceneToJson(spec));
  // Absent: frictionless.
  Scene plain = buildScene(parseScene(
      R"({"system": {"type": "cloth", "n": 4}, "effects": [{"type": "sphere"}, {"type": "floor"}]})",
      "t.json"));
  auto& p = dynamic_cast<MechanicalSystem&>(*plain.system);
  EXPECT_EQ(p.findProjection<SphereCollider>()->friction(), 0.0);
  EXPECT_EQ(p.findProjection<FloorCollider>()->friction(), 0.0);
  for (const char* type : {"sphere", "floor"}) {
    const std::string error =
        test::sceneErrorOf(std::string(R"({"system": {"type": "cloth"}, "effects": [{"type": ")") +
                           type + R"(", "friction": -0.5}]})");
    EXPECT_NE(error.find("t.json"), std::string::npos) << error;
    EXPECT_NE(error.find("effects[0].friction: found -0.5, expected a finite number >= 0"),
              std::string::npos)
        << error;
  }
}

// --- the triangles against the sphere ---

// The point of triangle (a, b, c) at barycentric (i, j, k) / m.
Eigen::Vector3d sample(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       int i, int j, int m) {
  return (double(m - i - j) * a + double(i) * b + double(j) * c) / m;
}

// The smallest distance from the centre to the points of a 10 x 10 barycentric grid over each
// triangle of the surface, minus the radius (< 0: a point inside the sphere).
double deepestSample(ConstPoints x, const std::vector<Eigen::Vector3i>& triangles,
                     const SphereCollider& sphere) {
  constexpr int m = 10;
  double nearest2 = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& t : triangles) {
    // Relative to the centre: a sample is x_0 - centre + (i (x_1 - x_0) + j (x_2 - x_0)) / m.
    const Eigen::Vector3d a = x.col(t[0]) - sphere.center();
    const Eigen::Vector3d e = (x.col(t[1]) - x.col(t[0])) / m, f = (x.col(t[2]) - x.col(t[0])) / m;
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j) {
        const double px = a.x() + i * e.x() + j * f.x(), py = a.y() + i * e.y() + j * f.y(),
                     pz = a.z() + i * e.z() + j * f.z();
        nearest2 = std::min(nearest2, px * px + py * py + pz * pz);
      }
  }
  return std::sqrt(nearest2) - sphere.radius();
}

TEST(TrianglesAndTheSphere, TheClosestPointOnATriangleIsNoFartherThanAnyOfItsPoints) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  constexpr int m = 40;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)),
        c(u(rng), u(rng), u(rng)), p = 2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d beta = closestOnTriangle(p, a, b, c);
    ASSERT_GE(beta.minCoeff(), 0.0);
    ASSERT_NEAR(beta.sum(), 1.0, 1e-12);
    const double best = (beta[0] * a + beta[1] * b + beta[2] * c - p).norm();
    double grid = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j) grid = std::min(grid, (sample(a, b, c, i, j, m) - p).norm());
    // No point of the triangle is nearer, and the grid's nearest is within its spacing.
    const double spacing = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}) / m;
    EXPECT_LE(best, grid + 1e-12) << trial;
    EXPECT_GE(best, grid - spacing) << trial;
  }
}

// A large triangle falling flat onto the sphere, its three corners beyond the sphere's
// outline (none ever touches it): only the triangles' pass stops it.
double deepestOfAFallingTriangle(bool keepOut) {
  auto sys = std::make_unique<MechanicalSystem>("sheet");
  const Eigen::Vector3d corners[] = {{-1.2, 1, -1}, {1.2, 1, -1}, {0, 1, 1.5}};
  for (const auto& x : corners) sys->addParticle(x, 1.0);
  sys->addEffect(std::make_unique<Gravity>(sys->masses(), Eigen::Vector3d(0, -kG, 0)));
  const std::vector<Eigen::Vector3i> triangles = {{0, 1, 2}};
  sys->setSurface(triangles);
  auto& sphere =
      sys->addProjection(std::make_unique<SphereCollider>(Eigen::Vector3d::Zero(), 0.5, 0.03, 0.0));
  sys->finalize();
  if (keepOut) sphere.keepOut(triangles, sys->inverseMasses());
  Simulation sim(std::move(sys), findStepper('r')->make(), 0.01);
  double worst = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 100; ++k) {
    EXPECT_TRUE(sim.step());
    worst = std::min(worst, deepestSample(positions(sim.system().state()), triangles, sphere));
  }
  return worst;
}

TEST(TrianglesAndTheSphere, AFallingTriangleCutsThroughTheSphereUnlessItsTrianglesAreKeptOut) {
  EXPECT_LT(deepestOfAFallingTriangle(false), -0.2) << "the check can fail";
  EXPECT_GE(deepestOfAFallingTriangle(true), 0.0);
}

// The drape at 4 x 4: its triangles (2/3 wide) sag between the particles lying on the
// sphere by about ρ²/2r ≈ 0.2 (ρ = 0.47, the circumradius), far more than the thickness hides.
double deepestOfTheCoarseDrape(bool keepOut) {
  SceneOptions o;
  o.clothSize = 4;
  Scene drape = findScene("drape")->make(o);
  auto& cloth = dynamic_cast<MechanicalSystem&>(*drape.system);
  SphereCollider& sphere = *cloth.findProjection<SphereCollider>();
  if (!keepOut) sphere.keepOut({}, {});
  Simulation sim(std::move(drape.system), findStepper(drape.solver)->make(), drape.stepSize);
  double worst = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 300; ++k) {
    EXPECT_TRUE(sim.step());
    worst = std::min(worst, deepestSample(positions(cloth.state()), cloth.surface(), sphere));
  }
  return worst;
}

TEST(TrianglesAndTheSphere, ACoarseDrapeCutsIntoTheSphereUnlessItsTrianglesAreKeptOut) {
  EXPECT_LT(deepestOfTheCoarseDrape(false), -0.1) << "the check can fail";
  EXPECT_GE(deepestOfTheCoarseDrape(true), 0.0);
}

TEST(TrianglesAndTheSphere, NoPointOfTheDrapedClothIsInsideTheSphere) {
  // 10 s: it lands, drapes and settles. Unoptimized and sanitized builds (several minutes for
  // that) check the landing and the first second of draping.
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  const double duration = 1.5;
#else
  const double duration = 10.0;
#endif
  Scene drape = findScene("drape")->make({});
  auto& cloth = dynamic_cast<MechanicalSystem&>(*drape.system);
  const SphereCollider& sphere = *cloth.findProjection<SphereCollider>();
  ASSERT_EQ(sphere.keptOut().size(), cloth.surface().size());
  Simulation sim(std::move(drape.system), findStepper(drape.solver)->make(), drape.stepSize);
  for (int k = 0; k * drape.stepSize < duration; ++k) {
    ASSERT_TRUE(sim.step()) << *sim.divergence();
    ASSERT_GE(deepestSample(positions(cloth.state()), cloth.surface(), sphere), 0.0)
        << "step " << k;
  }
}

}  // namespace
}  // namespace a3
