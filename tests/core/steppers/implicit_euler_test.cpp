// Implicit Euler's contract beyond the oscillator: refusal of first-order systems, pattern
// rebuilt when effects change, iterations reported.

#include "steppers/implicit_euler.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "a3/force_jacobian.h"
#include "a3/stepper_registry.h"
#include "dense_jacobian.h"
#include "forces/viscous_drag.h"
#include "parallel/parallel_for.h"
#include "scene/scene_registry.h"
#include "systems/cloth_system.h"
#include "systems/pendulum_system.h"
#include "systems/simple_system.h"
#include "thread_limit.h"

namespace a3 {
namespace {

TEST(MechanicalSteppers, RefuseAFirstOrderSystemNamingStepperAndSystem) {
  for (char letter : {'i', 'v'}) {
    SimpleSystem sys;
    auto stepper = findStepper(letter)->make();
    try {
      stepper->takeStep(sys, 0.1);
      ADD_FAILURE() << letter << " accepted SimpleSystem";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string(stepper->name())), std::string::npos) << what;
      EXPECT_NE(what.find("'simple'"), std::string::npos) << what;
    }
  }
}

TEST(ImplicitEuler, ReportsIterationsAndRebuildsWhenEffectsChange) {
  ClothParams p = ClothParams::classic();
  p.n = 6;
  ClothSystem a(p), b(p);
  ImplicitEuler ia, ib;
  for (int k = 0; k < 10; ++k) {
    ia.takeStep(a, 0.02);
    ib.takeStep(b, 0.02);
  }
  EXPECT_GT(ia.lastStep().linearIterations, 0);
  EXPECT_TRUE(ia.lastStep().converged);
  // Remove the drag from a: the stepper must notice (structureVersion) and follow a fresh one.
  ASSERT_TRUE(a.removeEffect(a.find<ViscousDrag>()));
  ASSERT_TRUE(b.removeEffect(b.find<ViscousDrag>()));
  ImplicitEuler fresh;
  for (int k = 0; k < 10; ++k) {
    ia.takeStep(a, 0.02);
    fresh.takeStep(b, 0.02);
  }
  EXPECT_LT((a.state() - b.state()).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(ImplicitEuler, NonConvergenceIsReportedNotHidden) {
  ClothSystem cloth;
  ImplicitEuler ie;
  for (int k = 0; k < 5; ++k) ie.takeStep(cloth, 0.05);  // moving and bent: a real solve
  ASSERT_GT(ie.lastStep().linearIterations, 2);
  ie.setMaxIterations(2);
  ie.takeStep(cloth, 0.05);
  EXPECT_FALSE(ie.lastStep().converged);
  EXPECT_EQ(ie.lastStep().linearIterations, 2);
  EXPECT_NE(ie.lastStep().message().find("conjugate gradients stopped after 2 iterations"),
            std::string::npos)
      << ie.lastStep().message();
}

TEST(ImplicitEuler, PendulumComesToRestWhereStaticsSays) {
  PendulumParams p;
  p.drag = 2.0;
  PendulumSystem sys(p);
  ImplicitEuler ie;
  for (int k = 0; k < 1200; ++k) {  // 60 s at h = 0.05
    ie.takeStep(sys, 0.05);
    sys.projectState();
  }
  // At rest the spring holds the weight: k (|d| - r) = m g, straight below the anchor.
  const Eigen::Vector3d expected =
      p.anchor - Eigen::Vector3d(0, p.restLength + p.mass * p.gravity / p.stiffness, 0);
  EXPECT_LT((positions(sys.state()).col(1) - expected).norm(), 1e-9);
  EXPECT_LT(velocities(sys.state()).col(1).norm(), 1e-9);
}

// One step solves the linearized backward Euler system, built here independently and densely:
// (M - h ∂F/∂v - h² ∂F/∂x) Δv = h (F + h ∂F/∂x v), with the pinned particles' Δv prescribed
// by their (swinging) trajectory; x' = x + h (v + Δv).
TEST(ImplicitEuler, StepSolvesTheLinearizedBackwardEulerSystem) {
  ClothParams p = ClothParams::classic();
  p.n = 5;
  ClothSystem cloth(p);
  cloth.swing().start(0.0);
  // A generic state: bent, stretched in places, moving.
  State X = cloth.state();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (Eigen::Index k = 0; k < X.size(); ++k) X[k] += u(rng) * (k < X.size() / 2 ? 1.0 : 10.0);
  const double t = 0.3, h = 0.05;
  cloth.setState(X, t);
  cloth.projectState();
  X = cloth.state();

  const int n = cloth.particleCount();
  const ConstPoints x = positions(std::as_const(X)), v = velocities(std::as_const(X));
  Eigen::Matrix3Xd F(3, n);
  cloth.forces(x, v, t, Points(F.data(), 3, n));
  ForceJacobian J;
  J.beginPattern(n);
  cloth.addForceJacobians(x, v, t, J);
  J.endPattern();
  cloth.addForceJacobians(x, v, t, J);
  const Eigen::MatrixXd Jx = test::dense(J, true), Jv = test::dense(J, false);
  Eigen::VectorXd mass(3 * n);
  for (int i = 0; i < n; ++i) mass.segment<3>(3 * i).setConstant(cloth.masses()[i]);
  const Eigen::Map<const Eigen::VectorXd> vFlat(v.data(), 3 * n), fFlat(F.data(), 3 * n);
  const Eigen::MatrixXd A = Eigen::MatrixXd(mass.asDiagonal()) - h * Jv - h * h * Jx;
  const Eigen::VectorXd b = h * (fFlat + h * Jx * vFlat);

  // Pinned Δv from the trajectory; the free particles solve A_ff Δv_f = b_f - A_fp Δv_p.
  std::vector<int> freeDof, pinDof;
  Eigen::VectorXd dv = Eigen::VectorXd::Zero(3 * n);
  std::vector<bool> pinned(n, false);
  for (const Pin& pin : cloth.pins()) {
    pinned[pin.particle] = true;
    dv.segment<3>(3 * pin.particle) = cloth.pinMotion(t + h).v - v.col(pin.particle);
  }
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) (pinned[i] ? pinDof : freeDof).push_back(3 * i + a);
  const Eigen::MatrixXd Aff = A(freeDof, freeDof), Afp = A(freeDof, pinDof);
  const Eigen::VectorXd dvFree = Aff.ldlt().solve(b(freeDof) - Afp * dv(pinDof));
  dv(freeDof) = dvFree;

  ImplicitEuler ie;
  ie.setTolerance(1e-13, 0.0);
  ie.takeStep(cloth, h);
  ASSERT_TRUE(ie.lastStep().converged) << ie.lastStep().message();
  const State& next = cloth.state();
  const Eigen::Map<const Eigen::VectorXd> vNext(velocities(next).data(), 3 * n);
  const Eigen::Map<const Eigen::VectorXd> xNext(positions(next).data(), 3 * n);
  const Eigen::Map<const Eigen::VectorXd> xFlat(x.data(), 3 * n);
  EXPECT_LT((vNext - (vFlat + dv)).cwiseAbs().maxCoeff(), 1e-10 * dv.cwiseAbs().maxCoeff());
  EXPECT_LT((xNext - (xFlat + h * (vFlat + dv))).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(cloth.time(), t + h, 1e-15);
}

// The default CG tolerance is set by accuracy: solving each step's linear system only to it
// (relative residual 1e-5) moves the cloth by less than 1e-4 of implicit Euler's own error,
// measured against RK4 at a step far below RK4's stability limit. (Measured: 5e-6 of it on the
// cloth at h = 1/60 and 3e-6 on the stiff cloth at 1/30; a tolerance of 1e-3 gives 1.2e-3 on
// both and fails.)
struct AccuracyCase {
  const char* scene;
  double h, until, referenceStep;
};

class ImplicitEulerTolerance : public ::testing::TestWithParam<AccuracyCase> {};

TEST_P(ImplicitEulerTolerance, CgErrorIsNegligibleBesideTheMethodsError) {
  const AccuracyCase c = GetParam();
  auto positionsAfter = [&](TimeStepper& stepper, double h) {
    Scene scene = findScene(c.scene)->make(SceneOptions{});
    ParticleSystem& sys = *scene.system;
    const long steps = std::lround(c.until / h);
    for (long k = 0; k < steps; ++k) {
      stepper.takeStep(sys, c.until / steps);
      sys.projectState();
      EXPECT_TRUE(stepper.lastStep().converged) << stepper.lastStep().message();
    }
    return Eigen::Matrix3Xd(positions(sys.state()));
  };
  auto worst = [](const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
    return (a - b).colwise().norm().maxCoeff();
  };
  ImplicitEuler byDefault, exact;
  exact.setTolerance(1e-13, 0.0);
  auto rk4 = findStepper('r')->make();
  const Eigen::Matrix3Xd reference = positionsAfter(*rk4, c.referenceStep);
  const Eigen::Matrix3Xd solved = positionsAfter(exact, c.h);
  const Eigen::Matrix3Xd loose = positionsAfter(byDefault, c.h);
  const double methodError = worst(solved, reference), cgError = worst(loose, solved);
  EXPECT_GT(methodError, 1e-3);  // the method's error is real, so the ratio means something
  EXPECT_LT(cgError, 1e-4 * methodError) << "method error " << methodError;
}

// CG's first guess is the best combination (in A's energy norm) of the last k steps' Δv. The
// spans are nested, so the guess's error cannot grow with k; on a smooth motion successive Δv
// are nearly dependent and the guess is close. Also on the stiff cloth, whose Δv alternate
// from step to step (there, extrapolating the last three Δv instead needs more iterations
// than starting from the last Δv: 51.2 against 37.2 per step over 20 s at h = 1/30). Measured
// per step at k = 0, 1, 3: 19.4, 16.0, 11.0 on the cloth; 67.2, 64.0, 58.0 on the stiff cloth
// (its first 2 s, while it falls and swings).
struct WarmStartCase {
  const char* scene;
  double h;
  int steps;
};

class ImplicitEulerWarmStart : public ::testing::TestWithParam<WarmStartCase> {};

TEST_P(ImplicitEulerWarmStart, MoreHistoryTakesFewerIterations) {
  const WarmStartCase c = GetParam();
  auto iterations = [&](int history) {
    Scene scene = findScene(c.scene)->make(SceneOptions{});
    ImplicitEuler stepper;
    stepper.setWarmStartHistory(history);
    long total = 0;
    for (int k = 0; k < c.steps; ++k) {
      stepper.takeStep(*scene.system, c.h);
      scene.system->projectState();
      EXPECT_TRUE(stepper.lastStep().converged) << stepper.lastStep().message();
      total += stepper.lastStep().linearIterations;
    }
    return total;
  };
  const long none = iterations(0), one = iterations(1), three = iterations(3);
  EXPECT_LT(one, none);
  EXPECT_LT(three, one) << none << " " << one << " " << three;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ImplicitEulerWarmStart,
                         ::testing::Values(WarmStartCase{"cloth", 1.0 / 60, 120},
                                           WarmStartCase{"stiff-cloth", 1.0 / 30, 60}),
                         [](const auto& info) {
                           std::string name = info.param.scene;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

// `steps` steps of h, each followed by the projection; the state after them.
State run(ImplicitEuler& stepper, ParticleSystem& sys, double h, int steps) {
  for (int k = 0; k < steps; ++k) {
    stepper.takeStep(sys, h);
    sys.projectState();
  }
  return sys.state();
}

// A reset (a jump back in time) clears the history: the stepper then repeats, bit for bit,
// what a fresh one does, also after steps of another h.
TEST(ImplicitEuler, ResetStartsTheWarmStartAfresh) {
  Scene fresh = findScene("cloth")->make(SceneOptions{});
  ImplicitEuler first;
  const State expected = run(first, *fresh.system, 1.0 / 60, 30);

  Scene used = findScene("cloth")->make(SceneOptions{});
  ImplicitEuler stepper;
  run(stepper, *used.system, 1.0 / 60, 30);
  used.system->reset();
  EXPECT_TRUE(run(stepper, *used.system, 1.0 / 60, 30) == expected) << "after a reset";

  // A different h for a few steps, then back at t = 0 with the first h.
  used.system->reset();
  run(stepper, *used.system, 1.0 / 50, 5);
  used.system->reset();
  EXPECT_TRUE(run(stepper, *used.system, 1.0 / 60, 30) == expected) << "after another h";
}

// A new step size with no jump in time (the window's [ and ] keys) clears the history too: the
// history holds only steps of this step's h. The next steps are then, bit for bit, those of a
// fresh stepper from the same state. With the same h they are not: the history is in use, and
// a guess from it leaves CG a different (if as accurate) solution.
TEST(ImplicitEuler, NewStepSizeStartsTheWarmStartAfresh) {
  constexpr double h = 1.0 / 60;
  // Five steps of `next` after 30 of h, by the stepper that took those 30 or by a fresh one.
  auto after = [](double next, bool freshStepper) {
    Scene scene = findScene("cloth")->make(SceneOptions{});
    ImplicitEuler warm, fresh;
    run(warm, *scene.system, h, 30);
    return run(freshStepper ? fresh : warm, *scene.system, next, 5);
  };
  ASSERT_FALSE(after(h, false) == after(h, true)) << "the warm start is not in use";
  EXPECT_TRUE(after(1.0 / 50, false) == after(1.0 / 50, true));
}

// The stepper knows its system by MechanicalSystem::id, not by its address: a different system
// built where the last one was, with as many particles and the same structure version, gets a
// pattern of its own (this one has flex springs where the last had none, and other pins), and
// its steps are a fresh stepper's, bit for bit.
TEST(ImplicitEuler, ANewSystemWhereTheOldOneWasIsNotTakenForIt) {
  constexpr double h = 1.0 / 60;
  ClothParams first;
  first.n = 8;
  first.kFlex = 0.0;
  ClothParams second = first;
  second.kFlex = 2.0;
  second.kShear = 0.0;
  second.pins = std::vector<std::array<int, 2>>{{0, 3}, {0, 4}};
  std::optional<ClothSystem> slot;
  slot.emplace(first);
  const MechanicalSystem* address = &*slot;
  const unsigned version = slot->structureVersion();
  ImplicitEuler stepper;
  run(stepper, *slot, h, 5);

  slot.emplace(second);
  ASSERT_EQ(&*slot, address);
  ASSERT_EQ(slot->structureVersion(), version);
  ASSERT_EQ(slot->particleCount(), first.n * first.n);
  ClothSystem alone(second);
  ImplicitEuler fresh;
  EXPECT_TRUE(run(stepper, *slot, h, 5) == run(fresh, alone, h, 5));
}

// The solve's passes split over threads by particle blocks, and its sums are taken per block
// in a fixed order: the same bits for 1, 2 or 3 threads, with either preconditioner, on
// springs and on triangles, over steps whose warm starts carry any difference forward.
TEST(ImplicitEuler, TheSolveGivesTheSameBitsOnAnyThreadCount) {
  ClothParams springs;
  springs.n = 64;
  const ClothParams triangles = withTriangles(springs);
  for (const ClothParams& params : {springs, triangles})
    for (const Preconditioner pre : {Preconditioner::kBlockJacobi, Preconditioner::kMultigrid}) {
      const auto run = [&](int threads) {
        const ThreadLimit limit(threads);
        ClothSystem cloth(params);
        ImplicitEuler stepper;
        stepper.setPreconditioner(pre);
        for (int k = 0; k < 8; ++k) {
          const std::uint64_t before = splitLoops();
          stepper.takeStep(cloth, 1.0 / 60.0);
          EXPECT_EQ(splitLoops() > before, threads > 1) << "step " << k;
        }
        return State(cloth.state());
      };
      const State one = run(1);
      ASSERT_TRUE(one.allFinite());
      for (const int threads : {2, 3}) {
        const State many = run(threads);
        EXPECT_EQ((one.array() != many.array()).count(), 0)
            << threads << " threads, " << (params.triangles ? "triangles" : "springs") << ", "
            << toString(pre);
      }
    }
}

TEST(MechanicalSystem, IdsDifferAndAMoveDrawsNewOnes) {
  ClothSystem a, b;
  EXPECT_NE(a.id(), b.id());
  const std::uint64_t before = a.id();
  ClothSystem moved(std::move(a));
  EXPECT_NE(moved.id(), before);
  EXPECT_NE(a.id(), before);  // the moved-from system is not the one it was
  EXPECT_NE(moved.id(), a.id());
}

INSTANTIATE_TEST_SUITE_P(Scenes, ImplicitEulerTolerance,
                         ::testing::Values(AccuracyCase{"cloth", 1.0 / 60, 2.0, 2e-4},
                                           AccuracyCase{"stiff-cloth", 1.0 / 30, 1.0, 5e-5}),
                         [](const auto& info) {
                           std::string name = info.param.scene;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace a3
