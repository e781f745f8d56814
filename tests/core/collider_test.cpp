// Sphere and floor: no particle inside after any step; a particle at rest gains no energy.

#include <gtest/gtest.h>

#include "a3/cloth_system.h"
#include "a3/floor_collider.h"
#include "a3/gravity.h"
#include "a3/scene_builder.h"
#include "a3/scene_registry.h"
#include "a3/simulation.h"
#include "a3/sphere_collider.h"
#include "a3/stepper_registry.h"

namespace a3 {
namespace {

TEST(Colliders, DrapeNeverLeavesAParticleInsideTheSphereOrBelowTheFloor) {
  Scene drape = findScene("drape")->make({});
  auto& cloth = dynamic_cast<MechanicalSystem&>(*drape.system);
  const auto* sphere = cloth.findConstraint<SphereCollider>();
  const auto* floor = cloth.findConstraint<FloorCollider>();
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

// The drape dropped off-centre (the sphere 0.25 to the side): frictionless, the cloth slides off
// the sphere to the floor (y = -0.5) within 6 s; with the scene's friction it stays on, hanging
// around the sphere with its mean height near the centre's (y = 0), far above the floor.
TEST(Colliders, TheDrapesFrictionHoldsAClothDroppedOffCentreOnTheSphere) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "two 6 s drapes: optimized, unsanitized builds";
#endif
  for (bool friction : {false, true}) {
    SceneSpec spec = findScene("drape")->spec({});
    for (EffectSpec& e : spec.effects) {
      if (auto* sphere = std::any_cast<SphereParams>(&e.params)) {
        EXPECT_GT(sphere->friction, 0.0);
        sphere->center = Eigen::Vector3d(0.25, 0, 0.1);
        if (!friction) sphere->friction = 0;
      }
      if (auto* floor = std::any_cast<FloorParams>(&e.params); floor && !friction)
        floor->friction = 0;
    }
    Scene drape = buildScene(spec);
    auto& cloth = dynamic_cast<MechanicalSystem&>(*drape.system);
    Simulation sim(std::move(drape.system), findStepper(drape.solver)->make(), drape.stepSize);
    ASSERT_EQ(sim.advance(600), 600);
    const double meanHeight = positions(cloth.state()).row(1).mean();
    if (friction)
      EXPECT_GT(meanHeight, -0.2) << "it stays on the sphere";
    else
      EXPECT_LT(meanHeight, -0.3) << "it slides off to the floor at -0.5";
  }
}

TEST(Colliders, ParticlesRestingOnTheSphereAndTheFloorGainNoEnergy) {
  for (char letter : {'e', 't', 'r'}) {
    MechanicalSystem sys("beads");
    sys.addParticle(Eigen::Vector3d(0, 0.5, 0), 1.0);   // on top of the sphere
    sys.addParticle(Eigen::Vector3d(2, -0.5, 1), 1.0);  // on the floor
    sys.addEffect(std::make_unique<Gravity>(sys.masses(), Eigen::Vector3d(0, -9.8, 0)));
    sys.addConstraint(std::make_unique<SphereCollider>(Eigen::Vector3d::Zero(), 0.5, 0.0));
    sys.addConstraint(std::make_unique<FloorCollider>(-0.5));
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
  const auto& floor = sys.addConstraint(std::make_unique<FloorCollider>(-1.0));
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
  EXPECT_LE(cloth.findConstraint<SphereCollider>()->violation(positions(cloth.state())), 1e-12);
  Scene plain = findScene("cloth")->make({});
  EXPECT_FALSE(moveSphere(*plain.system, Eigen::Vector3d(1, 0, 0)));
}

}  // namespace
}  // namespace a3
