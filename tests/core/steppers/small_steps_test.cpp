// The position-based stepper (solver x): its order against RK4 on the spring cloth, the strain
// limit it holds, its energy, its thread independence, and the rows it takes.

#include "steppers/small_steps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "a3/parallel.h"
#include "a3/stepper_registry.h"
#include "forces/springs.h"
#include "parallel/parallel_for.h"
#include "projections/floor_collider.h"
#include "projections/strain_limit.h"
#include "scene/scene_registry.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

// The default cloth without its strain limit: springs, dampers, drag and gravity only.
ClothParams springCloth(int n) {
  ClothParams p;
  p.n = n;
  p.strainLimit.reset();
  return p;
}

// Positions after T seconds of solver x at step h with `substeps` substeps.
Eigen::Matrix3Xd smallSteps(const ClothParams& p, double h, int substeps, double T) {
  ClothSystem sys(p);
  SmallSteps x;
  StepperOptions o;
  o.substeps = substeps;
  x.configure(o);
  const long steps = std::lround(T / h);
  for (long k = 0; k < steps; ++k) {
    x.takeStep(sys, h);
    sys.projectState(h);
  }
  return positions(sys.state());
}

Eigen::Matrix3Xd rk4(const ClothParams& p, double h, double T) {
  ClothSystem sys(p);
  auto r = findStepper('r')->make();
  const long steps = std::lround(T / h);
  for (long k = 0; k < steps; ++k) {
    r->takeStep(sys, h);
    sys.projectState(h);
  }
  return positions(sys.state());
}

// As the substep h_s halves, the distance to RK4's trajectory halves: order 1 (a spring row of
// compliance 1/k is its spring's force as h_s -> 0).
TEST(SmallSteps, ConvergesToTheRK4TrajectoryAtOrderOne) {
  const ClothParams p = springCloth(8);
  const double T = 0.5, h = 1.0 / 60;
  const Eigen::Matrix3Xd reference = rk4(p, 1e-4, T);
  double previous = 0;
  for (int substeps : {4, 8, 16, 32}) {
    const double error = (smallSteps(p, h, substeps, T) - reference).norm();
    if (previous > 0) {
      const double order = std::log2(previous / error);
      std::printf("substeps %d: error %.3g, observed order %.3f\n", substeps, error, order);
      EXPECT_NEAR(order, 1.0, 0.15) << "at " << substeps << " substeps";
    }
    previous = error;
  }
  EXPECT_EQ(SmallSteps().order(), 1);
}

double largestStrain(const ClothSystem& sys) {
  const Springs& springs = *sys.find<Springs>();
  const ConstPoints x = positions(sys.state());
  double strain = 0;
  for (int s = 0; s < springs.size(); ++s)
    if (springs.kind(s) != SpringKind::kFlex)
      strain = std::max(
          strain,
          (x.col(springs.first(s)) - x.col(springs.second(s))).norm() / springs.restLength(s) - 1);
  return strain;
}

// Hanging at rest (after the fall), the rows hold the 5% limit to within a twentieth of it
// before the after-step projection runs: that is the stepper's own work.
TEST(SmallSteps, HoldsTheHangingClothNearItsStrainLimitBeforeAnyProjection) {
  ClothParams p;
  p.n = 15;
  ClothSystem sys(p);
  SmallSteps x;
  const double h = 1.0 / 60;
  for (int k = 0; k < 600; ++k) {
    x.takeStep(sys, h);
    sys.projectState(h);
  }
  x.takeStep(sys, h);
  EXPECT_LT(largestStrain(sys), p.strainLimit->max * 1.05);
  EXPECT_GT(largestStrain(sys), p.strainLimit->max * 0.9) << "the springs alone sag further";
}

// The rigid rows carry a share of their multiplier from one substep to the next
// (SmallSteps::kWarmStart), so that the rows that hold the cloth's weight at its pins need not
// be stretched by it anew each substep: the 64 x 64 cloth falling from flat and hanging for
// 5 s is stretched at most 8% before any projection (6.2% measured; 6.8% with half the
// multiplier carried, 14.5% when every substep started from λ = 0).
TEST(SmallSteps, HoldsTheFallingFineClothNearItsLimitBeforeAnyProjection) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "5 s of a 64 x 64 cloth: optimized, unsanitized builds";
#endif
  ClothParams p;
  p.n = 64;
  ClothSystem sys(p);
  SmallSteps x;
  const double h = 1.0 / 60;
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    x.takeStep(sys, h);
    worst = std::max(worst, largestStrain(sys));
    sys.projectState(h);
  }
  std::printf("64 x 64: largest strain before the projections %.2f%%\n", 100 * worst);
  EXPECT_LT(worst, 0.08);
}

// The colliders (floor, sphere, self-collision: the projections that give no rows) hold at the
// end of every substep. The heap at 15 x 15 falls edge-on at up to 5 m/s onto the floor and
// folds onto itself: after each step, before the after-step projections, no particle is below
// the floor by more than a millimetre (a whole step of that fall, v h, is 8 cm; projected only
// after the step, the cloth was found 1.4 cm below it), and after them no spring is stretched
// beyond 1.1 times its limit (12.7% when the colliders held only after the step, the collisions
// and the rows undoing each other).
TEST(SmallSteps, HoldsTheCollidersInEverySubstep) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "4 s of self-collision in every substep: unsanitized builds";
#endif
  SceneOptions options;
  options.clothSize = 15;
  Scene heap = findScene("heap")->make(options);
  auto& cloth = static_cast<ClothSystem&>(*heap.system);
  const FloorCollider& floor = *cloth.findProjection<FloorCollider>();
  const double limit = cloth.findProjection<StrainLimit>()->params().max;
  SmallSteps x;
  const double h = 1.0 / 60;
  double below = 0, strain = 0;
  for (int k = 0; k < 240; ++k) {
    x.takeStep(cloth, h);
    below = std::max(below, floor.violation(positions(cloth.state())));
    cloth.projectState(h);
    strain = std::max(strain, largestStrain(cloth));
  }
  std::printf("heap: %.2g m below the floor at most after a step, largest strain %.2f%%\n", below,
              100 * strain);
  EXPECT_LT(below, 1e-3);
  EXPECT_LT(strain, 1.1 * limit);
}

// Gauss-Seidel follows the order of its rows, which is not mirror symmetric: the first cloth
// with dampers (symmetric forces) stays symmetric only to x's accuracy, an asymmetry that
// halves with the substep (order 1), where every evalF solver keeps it to round-off
// (cloth_stability_test.cpp).
TEST(SmallSteps, MirrorAsymmetryHalvesWithTheSubstep) {
  auto asymmetry = [](int substeps) {
    ClothParams p = ClothParams::classic();
    p.damping = ClothParams{}.damping;
    ClothSystem cloth(p);
    SmallSteps x;
    StepperOptions o;
    o.substeps = substeps;
    x.configure(o);
    for (int k = 0; k < 300; ++k) {
      x.takeStep(cloth, 1.0 / 60);
      cloth.projectState(1.0 / 60);
    }
    const ConstPoints X = positions(cloth.state());
    const int n = cloth.n();
    const double cx = p.origin.x() + 0.5 * p.width;
    double worst = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Eigen::Vector3d a = X.col(cloth.indexOf(i, j)),
                              b = X.col(cloth.indexOf(i, n - 1 - j));
        worst = std::max({worst, std::abs((a.x() - cx) + (b.x() - cx)), std::abs(a.y() - b.y()),
                          std::abs(a.z() - b.z())});
      }
    return worst;
  };
  const double coarse = asymmetry(20), fine = asymmetry(40);
  std::printf("asymmetry after 5 s: %.3g at 20 substeps, %.3g at 40\n", coarse, fine);
  EXPECT_NEAR(std::log2(coarse / fine), 1.0, 0.15);
  EXPECT_LT(coarse, 1e-3 * ClothParams::classic().width);
}

// The spring cloth without dampers or drag: energy can only leave (XPBD's substeps are
// dissipative), never come in.
TEST(SmallSteps, NeverGainsEnergyWithoutASource) {
  ClothParams p = springCloth(10);
  p.damping = 0;
  p.drag = 0;
  ClothSystem sys(p);
  SmallSteps x;
  const double e0 = sys.energy(sys.state(), 0);
  for (int k = 0; k < 600; ++k) {
    x.takeStep(sys, 1.0 / 60);
    sys.projectState(1.0 / 60);
    ASSERT_LE(sys.energy(sys.state(), sys.time()), e0 + 1e-9 * std::abs(e0)) << "step " << k;
  }
}

// The coloured sweeps give the same bits on one and on two threads.
TEST(SmallSteps, GivesTheSameBitsOnOneAndTwoThreads) {
  ClothParams p;
  p.n = 64;
  auto run = [&](int threads) {
    setThreadCount(threads);
    ClothSystem sys(p);
    SmallSteps x;
    const std::uint64_t split = splitLoops();
    for (int k = 0; k < 20; ++k) {
      x.takeStep(sys, 1.0 / 60);
      sys.projectState(1.0 / 60);
    }
    if (threads > 1) {
      EXPECT_GT(splitLoops(), split) << "no sweep was split over the threads";
    }
    std::printf("%d rows in %d paths, %d forests\n", x.rows().rows(), x.rows().paths(),
                x.rows().forests());
    setThreadCount(1);
    return State(sys.state());
  };
  const State one = run(1);
  const State two = run(2);
  EXPECT_EQ((one - two).cwiseAbs().maxCoeff(), 0.0);
}

// What the cloth gives: its springs as elastic rows of compliance 1/k with their dampers, its
// strain limit as unilateral rigid rows at (1 + max) r, and its tethers.
TEST(SmallSteps, TakesTheSpringsAndTheStrainLimitAsRows) {
  ClothParams p;
  p.n = 6;
  ClothSystem sys(p);
  SmallSteps x;
  x.takeStep(sys, 1.0 / 60);
  const Springs& springs = *sys.find<Springs>();
  const StrainLimit& limit = *sys.findProjection<StrainLimit>();
  const DistanceProjector& rows = x.rows();
  EXPECT_EQ(rows.rows(), springs.size() + limit.size() + limit.tethers());
  int elastic = 0, unilateral = 0;
  for (int k = 0; k < rows.rows(); ++k) {
    const DistanceRow r = rows.row(k);
    if (r.unilateral) {
      ++unilateral;
      EXPECT_EQ(r.compliance, 0.0);
    } else {
      ++elastic;
      EXPECT_GT(r.compliance, 0.0);
    }
  }
  EXPECT_EQ(elastic, springs.size());
  EXPECT_EQ(unilateral, limit.size() + limit.tethers());
}

}  // namespace
}  // namespace a3
