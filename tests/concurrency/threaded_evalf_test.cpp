// MechanicalSystem splits evalF and forces over threads by particle range: the same bits for
// any thread count, with or without effects that do not split (wind).

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "forces/wind.h"
#include "parallel/parallel_for.h"
#include "systems/cloth_system.h"
#include "thread_limit.h"

namespace a3 {
namespace {

// A 128 × 128 cloth (enough particles for several threads) in a generic state.
struct Fixture {
  explicit Fixture(bool wind) : cloth(params()) {
    if (wind) cloth.addEffect(std::make_unique<Wind>(WindParams{}, cloth.surface()));
    X = cloth.state();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (Eigen::Index k = 0; k < X.size(); ++k) X[k] += u(rng);
  }
  static ClothParams params() {
    ClothParams p = ClothParams::classic();
    p.n = 128;
    return p;
  }
  State evalF(int threads) const {
    const ThreadLimit limit(threads);
    State f;
    cloth.evalF(X, 0.3, f);
    return f;
  }
  Eigen::Matrix3Xd forces(int threads) const {
    const ThreadLimit limit(threads);
    Eigen::Matrix3Xd f(3, cloth.particleCount());
    cloth.forces(positions(X), velocities(X), 0.3, Points(f.data(), 3, f.cols()));
    return f;
  }
  ClothSystem cloth;
  State X;
};

// The 128 × 128 cloth has 16,384 particles: on 2 threads its evaluation is cut into 2 blocks of
// 8,192, on 3 into blocks of 5,462 (the last shorter, cut inside rows of 128), which the threads
// claim as they come; every evaluation gives the serial bits, and every one splits.
TEST(ThreadedEvalF, SameBitsForOneTwoAndThreeThreads) {
  for (bool wind : {false, true}) {
    const Fixture fx(wind);
    const std::uint64_t before = splitLoops();
    const State one = fx.evalF(1);
    const Eigen::Matrix3Xd f = fx.forces(1);
    ASSERT_EQ(splitLoops(), before) << "one thread never splits; wind " << wind;
    for (int threads : {2, 3})
      for (int k = 0; k < 4; ++k) {
        const std::uint64_t start = splitLoops();
        EXPECT_TRUE(one == fx.evalF(threads)) << threads << " threads, wind " << wind;
        EXPECT_TRUE(f == fx.forces(threads)) << threads << " threads, wind " << wind;
        ASSERT_EQ(splitLoops(), start + 2) << threads << " threads, wind " << wind;
      }
  }
}

TEST(ThreadedEvalF, ForcesAreTheSumOfTheEffects) {
  for (bool wind : {false, true}) {
    const Fixture fx(wind);
    const ConstPoints x = positions(fx.X), v = velocities(fx.X);
    Eigen::Matrix3Xd sum = Eigen::Matrix3Xd::Zero(3, fx.cloth.particleCount());
    for (const auto& effect : fx.cloth.effects())
      effect->addForces(x, v, 0.3, Points(sum.data(), 3, sum.cols()));
    const Eigen::Matrix3Xd f = fx.forces(2);
    EXPECT_LT((f - sum).cwiseAbs().maxCoeff(), 1e-12 * sum.cwiseAbs().maxCoeff())
        << "wind " << wind;
    // dx/dt = v and dv/dt = M⁻¹F for the free particles.
    const State d = fx.evalF(2);
    const ConstPoints dx = positions(d), dv = velocities(d);
    const Eigen::VectorXd& w = fx.cloth.inverseMasses();
    for (int i = 0; i < fx.cloth.particleCount(); ++i) {
      if (w[i] == 0.0) continue;
      EXPECT_TRUE(dx.col(i) == v.col(i)) << "particle " << i;
      EXPECT_TRUE(dv.col(i) == f.col(i) * w[i]) << "particle " << i;
    }
  }
}

}  // namespace
}  // namespace a3
