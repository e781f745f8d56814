// Sphere and floor: no particle inside after any step; a particle at rest gains no energy.

#include <gtest/gtest.h>

#include <cmath>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "forces/gravity.h"
#include "projections/floor_collider.h"
#include "projections/sphere_collider.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

TEST(Colliders, DrapeNeverLeavesAParticleInsideTheSphereOrBelowTheFloor) {
  Scene drape = findScene("drape")->make({});
  auto& cloth = dynamic_cast<MechanicalSystem&>(*drape.system);
  const auto* sphere = cloth.findProjection<SphereCollider>();
  const auto* floor = cloth.findProjection<FloorCollider>();
  ASSERT_TRUE(sphere && floor);
  Simulation sim(std::move(drape.system), findStepper('r')->make(), 0.005);
  double touched = 0.0;
  for (int k = 0; k < 1200; ++k) {  // 6 s: it falls, drapes, and its corners reach the floor
    ASSERT_TRUE(sim.step()) << *sim.divergence();
    const ConstPoints x = positions(cloth.state());
    ASSERT_LE(sphere->violation(x), 1e-9) << "step " << k;
    ASSERT_LE(floor->violation(x), 1e-9) << "step " << k;
    touched = std::max(touched, -(x.row(1).minCoeff() - floor->height()));
  }
  EXPECT_GT(touched, -1e-9) << "the cloth should reach the floor";
  // ... and it lies on the sphere: the centre particle sits at the collision radius.
  const int centre = dynamic_cast<const ClothSystem&>(cloth).indexOf(7, 7);
  EXPECT_NEAR((positions(cloth.state()).col(centre) - sphere->center()).norm(),
              sphere->radius() + sphere->thickness(), 1e-3);
}

// The mean height of scene `name`'s cloth 6 s after it was dropped off-centre (the sphere 0.25
// to the side), with the scene's friction on the sphere and the floor or without any.
double meanHeightDroppedOffCentre(const char* name, bool friction) {
  SceneSpec spec = findScene(name)->spec({});
  for (EffectSpec& e : spec.effects) {
    if (auto* sphere = std::any_cast<SphereParams>(&e.params)) {
      EXPECT_GT(sphere->friction, 0.0) << name;
      sphere->center = Eigen::Vector3d(0.25, 0, 0.1);
      if (!friction) sphere->friction = 0;
    }
    if (auto* floor = std::any_cast<FloorParams>(&e.params); floor && !friction)
      floor->friction = 0;
  }
  Scene drape = buildScene(spec);
  auto& cloth = dynamic_cast<MechanicalSystem&>(*drape.system);
  Simulation sim(std::move(drape.system), findStepper(drape.solver)->make(), drape.stepSize);
  const long steps = std::lround(6.0 / drape.stepSize);
  EXPECT_EQ(sim.advance(steps), steps) << name;
  return positions(cloth.state()).row(1).mean();
}

// The drape dropped off-centre: frictionless, the cloth slides off the sphere to the floor
// (y = -0.5) within 6 s; with the scene's friction it stays on, hanging around the sphere with
// its mean height near the centre's (y = 0), far above the floor. The same for the drape of
// triangles (drape-bw) under its own solver.
TEST(Colliders, TheDrapesFrictionHoldsAClothDroppedOffCentreOnTheSphere) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "four 6 s drapes: optimized, unsanitized builds";
#endif
  for (const char* name : {"drape", "drape-bw"}) {
    EXPECT_GT(meanHeightDroppedOffCentre(name, true), -0.2) << name << " stays on the sphere";
    EXPECT_LT(meanHeightDroppedOffCentre(name, false), -0.3)
        << name << " slides off to the floor at -0.5";
  }
}

// The drape of triangles, landed and at rest after 20 s of its own solver: its centre particle
// lies on the sphere at the collision radius, and nothing moves.
TEST(Colliders, TheDrapeOfTrianglesComesToRestOnTheSphere) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "20 s of the drape with self-collision: optimized, unsanitized builds";
#endif
  Scene drape = findScene("drape-bw")->make({});
  auto& cloth = dynamic_cast<ClothSystem&>(*drape.system);
  const auto* sphere = cloth.findProjection<SphereCollider>();
  ASSERT_NE(sphere, nullptr);
  Simulation sim(std::move(drape.system), findStepper(drape.solver)->make(), drape.stepSize);
  const long steps = std::lround(20.0 / drape.stepSize);
  ASSERT_EQ(sim.advance(steps), steps) << sim.divergence().value_or("");
  const int centre = cloth.indexOf(7, 7);
  EXPECT_NEAR((positions(cloth.state()).col(centre) - sphere->center()).norm(),
              sphere->radius() + sphere->thickness(), 1e-3);
  EXPECT_LT(velocities(cloth.state()).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(Colliders, ParticlesRestingOnTheSphereAndTheFloorGainNoEnergy) {
  for (char letter : {'e', 't', 'r'}) {
    MechanicalSystem sys("beads");
    sys.addParticle(Eigen::Vector3d(0, 0.5, 0), 1.0);   // on top of the sphere
    sys.addParticle(Eigen::Vector3d(2, -0.5, 1), 1.0);  // on the floor
    sys.addEffect(std::make_unique<Gravity>(sys.masses(), Eigen::Vector3d(0, -9.8, 0)));
    sys.addProjection(std::make_unique<SphereCollider>(Eigen::Vector3d::Zero(), 0.5, 0.0));
    sys.addProjection(std::make_unique<FloorCollider>(-0.5));
    sys.finalize();
    sys.projectState();
    auto stepper = findStepper(letter)->make();
    double e = sys.energy(sys.state(), 0);
    for (int k = 0; k < 4000; ++k) {
      stepper->takeStep(sys, 1e-3);
      sys.projectState();
      const double next = sys.energy(sys.state(), sys.time());
      // Gravity pulls them in during the step; the projection puts them back on the surface
      // and removes the inward velocity: exactly where they were, at rest.
      ASSERT_LE(next, e + 1e-12 * std::abs(e)) << letter << " step " << k;
      e = next;
    }
  }
}

TEST(Colliders, FloorStopsAFallingParticleAndKeepsItThere) {
  MechanicalSystem sys("ball");
  sys.addParticle(Eigen::Vector3d(0, 1, 0), 1.0, Eigen::Vector3d(0.5, 0, 0));
  sys.addEffect(std::make_unique<Gravity>(sys.masses(), Eigen::Vector3d(0, -9.8, 0)));
  const auto& floor = sys.addProjection(std::make_unique<FloorCollider>(-1.0));
  sys.finalize();
  auto rk4 = findStepper('r')->make();
  for (int k = 0; k < 3000; ++k) {
    rk4->takeStep(sys, 1e-3);
    sys.projectState();
    ASSERT_LE(floor.violation(positions(sys.state())), 0.0);
  }
  EXPECT_DOUBLE_EQ(positions(sys.state())(1, 0), -1.0);
  EXPECT_DOUBLE_EQ(velocities(sys.state())(1, 0), 0.0);
  EXPECT_NEAR(velocities(sys.state())(0, 0), 0.5, 1e-12) << "frictionless: it slides on";
}

TEST(Colliders, MovingTheSpherePushesParticlesOut) {
  Scene drape = findScene("drape")->make({});
  auto& cloth = dynamic_cast<MechanicalSystem&>(*drape.system);
  ASSERT_TRUE(moveSphere(*drape.system, Eigen::Vector3d(0, 0.8, 0)));  // into the cloth
  cloth.projectState();
  EXPECT_LE(cloth.findProjection<SphereCollider>()->violation(positions(cloth.state())), 1e-12);
  Scene plain = findScene("cloth")->make({});
  EXPECT_FALSE(moveSphere(*plain.system, Eigen::Vector3d(1, 0, 0)));
}

}  // namespace
}  // namespace a3
