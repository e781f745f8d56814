// The rigid constraints' force and projection: redundant and conflicting sets, the solvers
// that step them and the one that refuses, the projection, pins, and bad parameters.

#include "constraints/rigid_constraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "constraints/rigid_projection.h"
#include "constraints/rod_constraint.h"
#include "forces/gravity.h"
#include "systems/constrained_systems.h"

namespace a3 {
namespace {

// A triangle of rods hanging from pinned particle 0 (particles 1 and 2 free), swinging under
// gravity; with `duplicate`, the rod 1-2 twice.
std::unique_ptr<MechanicalSystem> triangle(bool duplicate) {
  auto s = std::make_unique<MechanicalSystem>("triangle");
  s->addParticle(Eigen::Vector3d(0, 1, 0), 1.0);
  s->addParticle(Eigen::Vector3d(0.8, 0.7, 0.1), 0.7);
  s->addParticle(Eigen::Vector3d(0.3, 0.2, -0.2), 1.1);
  s->pin(0);
  s->addEffect(std::make_unique<Gravity>(s->masses(), Eigen::Vector3d(0, -9.8, 0)));
  auto rod = [&](int i, int j) {
    const double L = (s->initialPosition(i) - s->initialPosition(j)).norm();
    s->addRigidConstraint(std::make_unique<RodConstraint>(i, j, L));
  };
  rod(1, 0);
  rod(2, 0);
  rod(2, 1);
  if (duplicate) rod(1, 2);
  s->finalize();
  return s;
}

TEST(RedundantConstraints, ADuplicatedRodChangesNothing) {
  auto plain = triangle(false), redundant = triangle(true);
  ASSERT_EQ(redundant->rigidConstraints().rows(), 4);
  auto a = findStepper('r')->make(), b = findStepper('r')->make();
  const double h = 1e-3;
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    a->takeStep(*plain, h);
    b->takeStep(*redundant, h);
    ASSERT_FALSE(redundant->findDivergence(redundant->state()))
        << *redundant->findDivergence(redundant->state());
    worst = std::max(worst, (plain->state() - redundant->state()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);
  // J W Jᵀ is singular; the compliance splits the rod's multiplier evenly between its copies.
  State f;
  redundant->evalF(redundant->state(), redundant->time(), f);
  plain->evalF(plain->state(), plain->time(), f);
  const Eigen::VectorXd& lambda = redundant->rigidConstraints().multipliers();
  EXPECT_NEAR(lambda[2], lambda[3], 1e-9 * std::abs(lambda[2]));
  EXPECT_NEAR(lambda[2] + lambda[3], plain->rigidConstraints().multipliers()[2],
              1e-8 * std::abs(lambda[2]));
  EXPECT_TRUE(redundant->rigidConstraints().lastSolve().converged);
  EXPECT_LT(redundant->rigidConstraints().lastSolve().unmet, 1e-10);
  std::printf("duplicated rod: worst state difference %.2e over 2 s, multipliers %.6g + %.6g\n",
              worst, lambda[2], lambda[3]);
}

// Two pinned particles 1.5 apart joined by a rod of length 1, and a bob on a rod from one of
// them: the short rod cannot hold.
TEST(ConflictingConstraints, ARodShorterThanItsPinnedEndsAreApartIsReported) {
  auto owned = std::make_unique<MechanicalSystem>("conflict");
  MechanicalSystem& s = *owned;
  s.addParticle(Eigen::Vector3d(0, 1, 0), 1.0);
  s.addParticle(Eigen::Vector3d(1.5, 1, 0), 1.0);
  s.addParticle(Eigen::Vector3d(0, 0, 0), 1.0);
  s.pin(0);
  s.pin(1);
  s.addEffect(std::make_unique<Gravity>(s.masses(), Eigen::Vector3d(0, -9.8, 0)));
  s.addRigidConstraint(std::make_unique<RodConstraint>(0, 1, 1.0));
  s.addRigidConstraint(std::make_unique<RodConstraint>(2, 0, 1.0));
  s.finalize();
  // The force stays finite: the pinned rod is left out of the solve.
  State f;
  s.evalF(s.state(), 0.0, f);
  EXPECT_TRUE(f.allFinite());
  EXPECT_EQ(s.rigidConstraints().multipliers()[0], 0.0);
  // The bob still hangs from its rod: its acceleration is 0 (gravity met by the rod).
  EXPECT_LT(velocities(f).col(2).norm(), 1e-12);
  Simulation sim(std::move(owned), findStepper('r')->make(), 0.01);
  EXPECT_FALSE(sim.step());
  ASSERT_TRUE(sim.divergence());
  const std::string& why = *sim.divergence();
  std::printf("%s\n", why.c_str());
  EXPECT_NE(why.find("rod between particles 0 and 1, length 1 cannot hold"), std::string::npos);
  EXPECT_NE(why.find("pinned"), std::string::npos);
  EXPECT_TRUE(sim.system().state().allFinite());
}

// A bob halfway between two pins 2.2 apart on two rods of length 1.05: both rods are 5% too
// short and the feedback asks each to pull the bob towards its pin, but the two rods lie on
// one line: J W Jᵀ is singular and the request is in its null space.
TEST(ConflictingConstraints, TwoRodsPullingApartOnOneLineAreReported) {
  auto owned = std::make_unique<MechanicalSystem>("stretched");
  MechanicalSystem& s = *owned;
  s.addParticle(Eigen::Vector3d(-1.1, 0, 0), 1.0);
  s.addParticle(Eigen::Vector3d(1.1, 0, 0), 1.0);
  s.addParticle(Eigen::Vector3d(0, 0, 0), 1.0);
  s.pin(0);
  s.pin(1);
  s.addRigidConstraint(std::make_unique<RodConstraint>(2, 0, 1.05));
  s.addRigidConstraint(std::make_unique<RodConstraint>(2, 1, 1.05));
  s.rigidConstraints().setFeedback(100.0, 20.0);
  s.finalize();
  State f;
  s.evalF(s.state(), 0.0, f);
  EXPECT_TRUE(f.allFinite());
  const RigidSolveStats& solve = s.rigidConstraints().lastSolve();
  EXPECT_NEAR(solve.unmet, 1.0, 1e-6);  // none of it can be met
  EXPECT_TRUE(s.rigidConstraints().multipliers().allFinite());
  EXPECT_LT(velocities(f).col(2).norm(), 1e-6);  // the two pulls cancel
  std::printf("multipliers %.3g and %.3g\n", s.rigidConstraints().multipliers()[0],
              s.rigidConstraints().multipliers()[1]);
  Simulation sim(std::move(owned), findStepper('r')->make(), 1e-3);
  EXPECT_FALSE(sim.step());
  ASSERT_TRUE(sim.divergence());
  const std::string& why = *sim.divergence();
  std::printf("%s\n", why.c_str());
  EXPECT_NE(why.find("the rigid constraints conflict"), std::string::npos);
  EXPECT_TRUE(sim.system().state().allFinite());
}

// The same rods with the bob off the line: the feedback drives it onto the line and past,
// and the run stops with a message rather than a NaN.
TEST(ConflictingConstraints, RodsTooShortToReachBothPinsStopTheRunWithAMessage) {
  auto owned = std::make_unique<MechanicalSystem>("stretched");
  MechanicalSystem& s = *owned;
  s.addParticle(Eigen::Vector3d(-1.1, 0, 0), 1.0);
  s.addParticle(Eigen::Vector3d(1.1, 0, 0), 1.0);
  s.addParticle(Eigen::Vector3d(0, -0.1, 0), 1.0);
  s.pin(0);
  s.pin(1);
  s.addRigidConstraint(std::make_unique<RodConstraint>(2, 0, 1.05));
  s.addRigidConstraint(std::make_unique<RodConstraint>(2, 1, 1.05));
  s.rigidConstraints().setFeedback(100.0, 20.0);
  s.finalize();
  Simulation sim(std::move(owned), findStepper('r')->make(), 1e-3);
  const long taken = sim.advance(5000);
  EXPECT_LT(taken, 5000);
  ASSERT_TRUE(sim.divergence());
  const std::string& why = *sim.divergence();
  std::printf("after %ld steps: %s\n", taken, why.c_str());
  EXPECT_TRUE(why.find("the rigid constraints conflict") != std::string::npos ||
              why.find("is broken") != std::string::npos)
      << why;
  EXPECT_TRUE(sim.system().state().allFinite());
}

TEST(RigidConstraints, ImplicitEulerRefusesThemNamingItselfAndTheSystem) {
  auto bead = makeBead();
  auto implicit = findStepper('i')->make();
  EXPECT_FALSE(findStepper('i')->rigidConstraints);
  try {
    implicit->takeStep(*bead, 0.01);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("solver i (ImplicitEuler)"), std::string::npos) << what;
    EXPECT_NE(what.find("'bead'"), std::string::npos) << what;
  }
  for (const StepperInfo& info : steppers()) {
    if (info.letter != 'i') {
      EXPECT_TRUE(info.rigidConstraints) << info.letter;
    }
  }
}

TEST(RigidConstraints, EverySolverButImplicitEulerHoldsTheBeadOnItsWire) {
  for (const StepperInfo& info : steppers()) {
    if (!info.rigidConstraints) continue;
    auto owned = makeBead();
    MechanicalSystem& s = *owned;
    Simulation sim(std::move(owned), info.make(), info.letter == 'e' ? 1e-4 : 2e-3);
    const long n = std::lround(5.0 / sim.stepSize());
    ASSERT_EQ(sim.advance(n), n) << info.letter << ": " << sim.divergence().value_or("");
    EXPECT_LT(s.rigidConstraints().violation(positions(s.state())), 1e-12) << info.letter;
    // ... and it moved along the wire (it started level with the centre).
    EXPECT_GT((positions(s.state()).col(0) - s.initialPosition(0)).norm(), 0.01) << info.letter;
    // The solvers that step through evalF hold it by the constraint force; x (XPBD) projects
    // the wire's rows in its substeps and solves for no force.
    if (info.letter == 'x') {
      EXPECT_EQ(s.rigidConstraints().solves(), 0u);
      continue;
    }
    EXPECT_GT(s.rigidConstraints().solves(), 0u);
    EXPECT_TRUE(s.rigidConstraints().lastSolve().converged);
  }
}

TEST(RigidConstraints, ReportTheirIterations) {
  auto chain = makeRodChain();
  auto rk4 = findStepper('r')->make();
  rk4->takeStep(*chain, 0.01);
  const RigidConstraints& rc = chain->rigidConstraints();
  EXPECT_EQ(rc.solves(), 4u);  // one per stage
  EXPECT_GE(rc.iterations(), 4u);
  EXPECT_LE(rc.lastSolve().iterations, 10 * rc.rows() + 20);
  EXPECT_TRUE(rc.lastSolve().converged);
  EXPECT_LE(rc.lastSolve().residual, rc.lastSolve().target);
}

// The warm start of the force's solve is forgotten by a reset: the run then repeats, bit for
// bit, what a fresh system does.
TEST(RigidConstraints, AResetRepeatsAFreshRunBitForBit) {
  auto run = [](MechanicalSystem& s, TimeStepper& stepper) {
    for (int k = 0; k < 200; ++k) {
      stepper.takeStep(s, 0.01);
      s.projectState(0.01);
    }
    return State(s.state());
  };
  auto fresh = makeRodChain(RodChainParams::rope());
  const State expected = run(*fresh, *findStepper('r')->make());
  auto used = makeRodChain(RodChainParams::rope());
  auto stepper = findStepper('r')->make();
  run(*used, *stepper);
  used->reset();
  EXPECT_TRUE(run(*used, *stepper) == expected);
}

TEST(RigidProjection, PutsAPerturbedStateBackOnCAndCdotWithoutMovingPins) {
  DoublePendulumParams p;
  p.drift = DriftControl{0.0, 0.0, true};
  auto s = makeDoublePendulum(p);
  State X = s->state();
  Points x = positions(X), v = velocities(X);
  x.col(1) += Eigen::Vector3d(0.01, -0.02, 0.005);
  x.col(2) += Eigen::Vector3d(-0.015, 0.01, 0.02);
  v.col(1) += Eigen::Vector3d(0.3, 0.2, -0.1);
  v.col(2) += Eigen::Vector3d(-0.2, 0.4, 0.3);
  x.col(0) += Eigen::Vector3d(0.1, 0.1, 0.1);  // the pin, off its anchor: put back first
  const Eigen::Vector3d anchor = s->initialPosition(0);
  s->setState(X, 0.0);
  s->projectState(0.0);
  const ConstPoints px = positions(s->state()), pv = velocities(s->state());
  EXPECT_EQ(px.col(0), anchor);
  EXPECT_EQ(pv.col(0), Eigen::Vector3d::Zero());
  const RigidConstraints& rc = s->rigidConstraints();
  EXPECT_LT(rc.rateViolation(px, pv), 1e-12);
  const auto* projection = s->findProjection<RigidProjection>();
  ASSERT_NE(projection, nullptr);
  EXPECT_TRUE(projection->lastProjection().converged);
  EXPECT_LE(projection->lastProjection().newtonIterations, 6);
  EXPECT_LT(rc.violation(px), 1e-13);
}

TEST(RigidProjection, TheCorrectionIsTheSmallestInTheMassNorm) {
  // One rod from a fixed point: the closest point of the sphere is along the radius.
  auto owned = std::make_unique<MechanicalSystem>("rod");
  owned->addParticle(Eigen::Vector3d(1.3, 0.2, 0), 2.0, Eigen::Vector3d(0.5, 0.7, 0));
  owned->addRigidConstraint(std::make_unique<RodConstraint>(0, Eigen::Vector3d::Zero(), 1.0));
  controlDrift(*owned, DriftControl{0.0, 0.0, true});
  owned->finalize();
  owned->projectState(0.0);
  const Eigen::Vector3d x = positions(owned->state()).col(0), v = velocities(owned->state()).col(0);
  const Eigen::Vector3d u = Eigen::Vector3d(1.3, 0.2, 0).normalized();
  EXPECT_LT((x - u).norm(), 1e-13);
  // v without its radial part.
  const Eigen::Vector3d v0(0.5, 0.7, 0);
  EXPECT_LT((v - (v0 - v0.dot(u) * u)).norm(), 1e-12);
}

TEST(RigidConstraints, RefuseBadParameters) {
  RigidConstraints rc;
  EXPECT_THROW(rc.setFeedback(-1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(rc.setFeedback(1.0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(rc.setTolerance(0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(rc.setTolerance(-1e-9, 1e-9), std::invalid_argument);
  EXPECT_THROW(rc.setCompliance(0.0), std::invalid_argument);
  EXPECT_THROW(rc.setCompliance(2.0), std::invalid_argument);
  EXPECT_THROW(rc.add(nullptr, 3), std::invalid_argument);
  BeadParams bead;
  bead.radius = -1.0;
  EXPECT_THROW(makeBead(bead), std::invalid_argument);
  bead = BeadParams{};
  bead.drift.stiffness = -5.0;
  EXPECT_THROW(makeBead(bead), std::invalid_argument);
  RodPendulumParams rod;
  rod.start = rod.anchor;
  EXPECT_THROW(makeRodPendulum(rod), std::invalid_argument);
  RodChainParams chain;
  chain.links = 0;
  EXPECT_THROW(makeRodChain(chain), std::invalid_argument);
  DoublePendulumParams pendulum;
  pendulum.length2 = 0.0;
  EXPECT_THROW(makeDoublePendulum(pendulum), std::invalid_argument);
  MechanicalSystem empty("empty");
  EXPECT_THROW(RigidProjection(empty, 0.0), std::invalid_argument);
  EXPECT_THROW(RigidProjection(empty, 1e-12, 0), std::invalid_argument);
}

TEST(ConstrainedSystems, DrawTheirRodsAndWires) {
  Geometry g;
  makeBead()->geometry(makeBead()->state(), g);
  EXPECT_EQ(g.guides.size(), std::size_t(2 * 96));
  EXPECT_TRUE(g.segments.empty());
  auto chain = makeRodChain(RodChainParams::rope());
  chain->geometry(chain->state(), g);
  EXPECT_TRUE(g.guides.empty());  // cleared: the chain has no wire
  ASSERT_EQ(g.segments.size(), 30u);
  for (int k = 0; k < 30; ++k) {
    EXPECT_EQ(std::min(g.segments[k].i, g.segments[k].j), k);
    EXPECT_EQ(std::max(g.segments[k].i, g.segments[k].j), k + 1);
  }
  auto pendulum = makeDoublePendulum();
  pendulum->geometry(pendulum->state(), g);
  EXPECT_EQ(g.segments.size(), 2u);
  EXPECT_TRUE(g.pinned[0]);
}

TEST(ConstrainedSystems, StartOnTheirConstraints) {
  for (auto* make : {+[] { return makeBead(); }, +[] { return makeRodPendulum(); },
                     +[] { return makeDoublePendulum(); }, +[] { return makeRodChain(); },
                     +[] { return makeRodChain(RodChainParams::rope()); }}) {
    auto s = make();
    EXPECT_LT(s->rigidConstraints().violation(positions(s->state())), 1e-15) << s->name();
    EXPECT_FALSE(s->findDivergence(s->state())) << s->name();
  }
}

}  // namespace
}  // namespace a3
