// The debug overlays' data against hand-computed cases: a spring's stretch at its ends, the
// contacts of the floor, a sphere and a surface with itself, a rod's force at rest, and
// nothing computed that was not asked for.

#include "system/overlays.h"

#include <gtest/gtest.h>

#include <memory>

#include "a3/mechanical_system.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "constraints/rigid_constraints.h"
#include "constraints/rod_constraint.h"
#include "forces/gravity.h"
#include "forces/springs.h"
#include "projections/floor_collider.h"
#include "projections/self_collision.h"
#include "projections/sphere_collider.h"
#include "scene/scene_registry.h"

namespace a3 {
namespace {

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  EXPECT_LE((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

TEST(StrainOverlay, ASpringStretchedByTenPercentGivesATenthAtItsEnds) {
  MechanicalSystem s("two");
  s.addParticle(Eigen::Vector3d(0, 0, 0), 1.0);
  s.addParticle(Eigen::Vector3d(1.1, 0, 0), 1.0);
  s.addParticle(Eigen::Vector3d(1.1, 0.9, 0), 1.0);
  auto& springs = s.addEffect(std::make_unique<Springs>());
  springs.add(0, 1, 1.0, 100.0, SpringKind::kStructural);
  springs.add(1, 2, 1.0, 100.0, SpringKind::kShear);  // compressed by 10%
  springs.add(0, 2, 0.5, 100.0, SpringKind::kFlex);   // flex springs are left out
  s.finalize();
  Geometry g;
  describeOverlays(s, kStrainOverlay, g);
  ASSERT_EQ(g.overlays.strain.size(), 3);
  EXPECT_NEAR(g.overlays.strain[0], 0.1, 1e-12);
  EXPECT_NEAR(g.overlays.strain[1], 0.1, 1e-12);
  EXPECT_EQ(g.overlays.strain[2], 0.0) << "a compressed spring stretches nothing";
  EXPECT_EQ(g.overlays.strainScale, 0.1) << "no strain limit: the scale's top is 10%";
  EXPECT_EQ(g.overlays.contacts.size(), 0u);
  EXPECT_EQ(g.overlays.velocities.cols(), 0) << "not asked for";
}

TEST(ContactOverlay, AParticleRestingOnTheFloorTouchesItWithNormalUp) {
  MechanicalSystem s("resting");
  s.addParticle(Eigen::Vector3d(0.3, -1.5, 0.2), 1.0);  // on the floor
  s.addParticle(Eigen::Vector3d(0.0, -1.0, 0.0), 1.0);  // above it
  s.addProjection(std::make_unique<FloorCollider>(-1.5));
  s.finalize();
  Geometry g;
  describeOverlays(s, kContactOverlay, g);
  ASSERT_EQ(g.overlays.contacts.size(), 1u);
  expectNear(g.overlays.contacts[0].point, Eigen::Vector3d(0.3, -1.5, 0.2), 1e-15);
  expectNear(g.overlays.contacts[0].normal, Eigen::Vector3d::UnitY(), 1e-15);
  EXPECT_EQ(g.overlays.strain.size(), 0) << "not asked for";
}

TEST(ContactOverlay, AParticleOnASphereTouchesItAlongTheRadius) {
  const Eigen::Vector3d c(1, 2, 3);
  const double reach = 0.5 + 0.03;
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, 2) / 3.0;
  const SphereCollider sphere(c, 0.5, 0.03);
  Eigen::Matrix3Xd x(3, 2);
  x.col(0) = c + reach * n;         // held at r + δ by the projection
  x.col(1) = c + 1.01 * reach * n;  // just off it
  std::vector<Contact> contacts;
  sphere.describeContacts(ConstPoints(x.data(), 3, 2), contacts);
  ASSERT_EQ(contacts.size(), 1u);
  expectNear(contacts[0].point, x.col(0), 1e-15);
  expectNear(contacts[0].normal, n, 1e-14);
}

TEST(ContactOverlay, AVertexWithinTheThicknessOfAnotherTriangleTouchesIt) {
  // Triangle 0 flat in y = 0; triangle 1 stands on it, its corner 3 at 0.01 above its inside.
  Eigen::Matrix3Xd x(3, 6);
  x.col(0) << 0, 0, 0;
  x.col(1) << 1, 0, 0;
  x.col(2) << 0, 0, 1;
  x.col(3) << 0.3, 0.01, 0.3;
  x.col(4) << 0.3, 0.6, 0.3;
  x.col(5) << 0.6, 0.6, 0.3;
  SelfCollisionParams p;
  p.thickness = 0.02;
  const SelfCollision self({Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(3, 4, 5)},
                           Eigen::VectorXd::Ones(6), p);
  std::vector<Contact> contacts;
  self.describeContacts(ConstPoints(x.data(), 3, 6), contacts);
  ASSERT_EQ(contacts.size(), 1u);
  expectNear(contacts[0].point, x.col(3), 1e-15);
  expectNear(contacts[0].normal, Eigen::Vector3d::UnitY(), 1e-12);
}

TEST(ForceOverlay, APendulumRodAtRestHoldsItsWeightAlongTheRod) {
  // A bob of mass m hanging at rest a length L under its fixed point: Jᵀλ = m g, upward.
  const double m = 0.7, g = 9.81, L = 1.3;
  MechanicalSystem s("pendulum");
  s.addParticle(Eigen::Vector3d(0.2, 1.0 - L, -0.4), m);
  s.addEffect(std::make_unique<Gravity>(s.masses(), Eigen::Vector3d(0, -g, 0)));
  s.addRigidConstraint(std::make_unique<RodConstraint>(0, Eigen::Vector3d(0.2, 1.0, -0.4), L));
  s.finalize();
  Geometry out;
  describeOverlays(s, kForceOverlay, out);
  ASSERT_EQ(out.overlays.constraintForces.cols(), 1);
  expectNear(out.overlays.constraintForces.col(0), Eigen::Vector3d(0, m * g, 0), 1e-9);
}

TEST(ForceOverlay, NoRigidConstraintsNoForces) {
  MechanicalSystem s("free");
  s.addParticle(Eigen::Vector3d(0, 0, 0), 1.0);
  s.finalize();
  Geometry out;
  describeOverlays(s, kForceOverlay, out);
  EXPECT_EQ(out.overlays.constraintForces.cols(), 0);
}

TEST(VelocityOverlay, TheVelocitiesAreTheStatesOwn) {
  MechanicalSystem s("moving");
  s.addParticle(Eigen::Vector3d(0, 0, 0), 1.0, Eigen::Vector3d(1, -2, 3));
  s.addParticle(Eigen::Vector3d(1, 0, 0), 1.0, Eigen::Vector3d(0, 0.5, 0));
  s.finalize();
  Geometry out;
  describeOverlays(s, kVelocityOverlay | kStrainOverlay, out);
  ASSERT_EQ(out.overlays.velocities.cols(), 2);
  expectNear(out.overlays.velocities.col(0), Eigen::Vector3d(1, -2, 3), 0);
  expectNear(out.overlays.velocities.col(1), Eigen::Vector3d(0, 0.5, 0), 0);
  EXPECT_EQ(out.overlays.strain.size(), 2) << "no springs: zero stretch everywhere";
  describeOverlays(s, 0, out);
  EXPECT_EQ(out.overlays.velocities.cols(), 0) << "an overlay turned off empties its data";
}

TEST(Overlays, EveryBuiltInSceneGivesFiniteDataOfItsSize) {
  for (const SceneInfo& entry : scenes()) {
    Scene scene = entry.make(SceneOptions{});
    Simulation sim(std::move(scene.system), findStepper(scene.solver)->make(), scene.stepSize);
    sim.advance(20);
    Geometry g;
    sim.system().geometry(sim.system().state(), g);
    describeOverlays(sim.system(),
                     kStrainOverlay | kContactOverlay | kForceOverlay | kVelocityOverlay, g);
    const OverlayData& o = g.overlays;
    const Eigen::Index n = g.points.cols();
    if (!sim.system().mechanical()) {
      EXPECT_EQ(o.strain.size() + o.velocities.cols(), 0) << entry.name;
      continue;
    }
    EXPECT_EQ(o.strain.size(), n) << entry.name;
    EXPECT_TRUE(o.strain.allFinite()) << entry.name;
    EXPECT_EQ(o.velocities.cols(), n) << entry.name;
    EXPECT_TRUE(o.constraintForces.cols() == 0 || o.constraintForces.cols() == n) << entry.name;
    EXPECT_TRUE(o.constraintForces.allFinite()) << entry.name;
    for (const Contact& c : o.contacts) EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12) << entry.name;
  }
}

}  // namespace
}  // namespace a3
