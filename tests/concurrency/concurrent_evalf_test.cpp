// Several threads evaluate one system at once: evalF, forces and project keep nothing of an
// evaluation in the system, so each thread gets, bit for bit, what a lone evaluation gets.
// Each thread evaluates its own state, so threads that shared scratch memory would mix
// states up; `make tsan` runs these tests under ThreadSanitizer, which reports such sharing
// even when the bits happen to come out right.

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "forces/wind.h"
#include "scene/scene_registry.h"
#include "systems/cloth_system.h"
#include "systems/constrained_systems.h"
#include "thread_limit.h"

namespace a3 {
namespace {

// Threads that evaluate at once, and evaluations each.
constexpr int kCallers = 3;
constexpr int kRepeats = 4;

// Runs body(k) for k = 0 … callers-1, each on a thread of its own, all starting together.
void atOnce(int callers, const std::function<void(int)>& body) {
  std::atomic<int> arrived{0};
  std::vector<std::thread> threads;
  for (int k = 0; k < callers; ++k)
    threads.emplace_back([&, k] {
      arrived.fetch_add(1);
      while (arrived.load() < callers) std::this_thread::yield();
      body(k);
    });
  for (std::thread& t : threads) t.join();
}

// The system's state moved by a small random amount of its own for each seed.
State perturbed(const ParticleSystem& sys, unsigned seed) {
  State X = sys.state();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (Eigen::Index k = 0; k < X.size(); ++k) X[k] += u(rng);
  return X;
}

// A 64 × 64 cloth in wind: 4096 particles, split over two or three threads when the limit
// allows, and an effect (wind) that does not split.
std::unique_ptr<ParticleSystem> windyCloth() {
  ClothParams p = ClothParams::classic();
  p.n = 64;
  auto cloth = std::make_unique<ClothSystem>(p);
  cloth->addEffect(std::make_unique<Wind>(WindParams{}, cloth->surface()));
  return cloth;
}

struct Case {
  std::string name;
  std::function<std::unique_ptr<ParticleSystem>()> make;
};

// Every built-in scene (small cloths), the large cloth, and the systems with rigid constraints
// (their force's solve takes turns).
std::vector<Case> cases() {
  std::vector<Case> out;
  for (const SceneInfo& info : scenes()) {
    const SceneInfo* scene = &info;
    out.push_back({std::string(info.name), [scene] {
                     SceneOptions o;
                     o.clothSize = 8;
                     return scene->make(o).system;
                   }});
  }
  out.push_back({"64x64 cloth in wind", windyCloth});
  out.push_back({"bead", [] { return std::unique_ptr<ParticleSystem>(makeBead()); }});
  out.push_back(
      {"double pendulum", [] { return std::unique_ptr<ParticleSystem>(makeDoublePendulum()); }});
  out.push_back({"rope", [] {
                   return std::unique_ptr<ParticleSystem>(makeRodChain(RodChainParams::rope()));
                 }});
  return out;
}

// evalF at state k (time 0.1 k), one call at a time on one thread.
std::vector<State> serialDerivatives(const ParticleSystem& sys) {
  const ThreadLimit limit(1);
  std::vector<State> out(kCallers);
  for (int k = 0; k < kCallers; ++k) sys.evalF(perturbed(sys, 7 + k), 0.1 * k, out[k]);
  return out;
}

TEST(ConcurrentEvalF, EveryCallerGetsTheSerialBits) {
  for (const Case& c : cases()) {
    const std::vector<State> expected = serialDerivatives(*c.make());
    for (int threads : {1, 2}) {
      // A new system: the first evaluations, which build any lazy plan, run at once too.
      const std::unique_ptr<const ParticleSystem> sys = c.make();
      std::vector<State> X(kCallers);
      for (int k = 0; k < kCallers; ++k) X[k] = perturbed(*sys, 7 + k);
      std::vector<int> wrong(kCallers, 0);
      const ThreadLimit limit(threads);
      atOnce(kCallers, [&](int k) {
        State f;
        for (int r = 0; r < kRepeats; ++r) {
          sys->evalF(X[k], 0.1 * k, f);
          wrong[k] += !(f == expected[k]);
        }
      });
      for (int k = 0; k < kCallers; ++k)
        EXPECT_EQ(wrong[k], 0) << c.name << ", thread limit " << threads << ", caller " << k
                               << ": evaluations unlike the serial one";
    }
  }
}

TEST(ConcurrentEvalF, ForcesOfEveryCallerAreTheSerialBits) {
  const auto sys = windyCloth();
  const auto& cloth = static_cast<const MechanicalSystem&>(*sys);
  const int n = cloth.particleCount();
  std::vector<State> states(kCallers);
  for (int k = 0; k < kCallers; ++k) states[k] = perturbed(cloth, 7 + k);
  const std::vector<State>& X = states;
  std::vector<Eigen::Matrix3Xd> expected(kCallers, Eigen::Matrix3Xd(3, n));
  for (int k = 0; k < kCallers; ++k) {
    const ThreadLimit limit(1);
    cloth.forces(positions(X[k]), velocities(X[k]), 0.1 * k, Points(expected[k].data(), 3, n));
  }
  std::vector<int> wrong(kCallers, 0);
  const ThreadLimit limit(2);
  atOnce(kCallers, [&](int k) {
    Eigen::Matrix3Xd f(3, n);
    for (int r = 0; r < kRepeats; ++r) {
      cloth.forces(positions(X[k]), velocities(X[k]), 0.1 * k, Points(f.data(), 3, n));
      wrong[k] += !(f == expected[k]);
    }
  });
  for (int k = 0; k < kCallers; ++k) EXPECT_EQ(wrong[k], 0) << "caller " << k;
}

TEST(ConcurrentProject, EveryCallerGetsTheSerialBits) {
  // The default cloth has Provot's strain limit; stretched by 30 % its springs are far beyond
  // it, so every projection sweeps.
  ClothParams p;
  p.n = 12;
  const ClothSystem cloth(p);
  ASSERT_NE(cloth.projections().size(), 0u);
  std::vector<State> X(kCallers), expected(kCallers);
  for (int k = 0; k < kCallers; ++k) {
    X[k] = perturbed(cloth, 7 + k);
    positions(X[k]) *= 1.3;
    expected[k] = X[k];
    cloth.project(expected[k], {}, 0.1 * k, 0.01);
  }
  ASSERT_FALSE(expected[0] == X[0]) << "the projection moved nothing";
  std::vector<int> wrong(kCallers, 0);
  atOnce(kCallers, [&](int k) {
    for (int r = 0; r < kRepeats; ++r) {
      State Y = X[k];
      cloth.project(Y, {}, 0.1 * k, 0.01);
      wrong[k] += !(Y == expected[k]);
    }
  });
  for (int k = 0; k < kCallers; ++k) EXPECT_EQ(wrong[k], 0) << "caller " << k;
}

TEST(ConcurrentProject, RigidConstraintsGiveEveryCallerTheSerialBits) {
  // The rope's projection onto its rods (Gauss-Newton, then the velocities) from states moved
  // off them.
  const std::unique_ptr<MechanicalSystem> rope = makeRodChain(RodChainParams::rope());
  std::vector<State> X(kCallers), expected(kCallers);
  for (int k = 0; k < kCallers; ++k) {
    X[k] = perturbed(*rope, 7 + k);
    expected[k] = X[k];
    rope->project(expected[k], {}, 0.1 * k, 0.01);
  }
  ASSERT_FALSE(expected[0] == X[0]) << "the projection moved nothing";
  std::vector<int> wrong(kCallers, 0);
  atOnce(kCallers, [&](int k) {
    for (int r = 0; r < kRepeats; ++r) {
      State Y = X[k];
      rope->project(Y, {}, 0.1 * k, 0.01);
      wrong[k] += !(Y == expected[k]);
    }
  });
  for (int k = 0; k < kCallers; ++k) EXPECT_EQ(wrong[k], 0) << "caller " << k;
}

}  // namespace
}  // namespace a3
