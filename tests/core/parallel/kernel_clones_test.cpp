// Every clone of the A3_KERNEL_CLONES loops gives the baseline's bits (kernel_clones.h): the
// spring forces through each spring kernel (uniform runs with and without dampers, runs whose
// springs differ, with and without dampers), implicit Euler steps, whose conjugate gradients
// run the vector and block-matrix kernels, and RK4 steps of the small cloth (its stage
// arithmetic, gravity, drag and the runs of springs joined across the rows).

#include "parallel/kernel_clones.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <ostream>
#include <random>
#include <vector>

#include "forces/springs.h"
#include "steppers/implicit_euler.h"
#include "steppers/rk4.h"
#include "systems/cloth_system.h"

namespace a3 {

// Test messages name the clone.
void PrintTo(KernelClone clone, std::ostream* os) { *os << kernelCloneName(clone); }

namespace {

// Calls one clone for one scope, then the one before.
class CloneChoice {
 public:
  explicit CloneChoice(KernelClone clone) : before_(kernelClone()) {
    EXPECT_TRUE(setKernelClone(clone)) << kernelCloneName(clone);
  }
  ~CloneChoice() { setKernelClone(before_); }
  CloneChoice(const CloneChoice&) = delete;
  CloneChoice& operator=(const CloneChoice&) = delete;

 private:
  KernelClone before_;
};

Eigen::Matrix3Xd springForces(const Springs& springs, const Eigen::Matrix3Xd& x,
                              const Eigen::Matrix3Xd& v) {
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  springs.addForces(ConstPoints(x.data(), 3, x.cols()), ConstPoints(v.data(), 3, v.cols()), 0.0,
                    Points(f.data(), 3, f.cols()));
  return f;
}

// Springs that are not a grid: runs whose rest lengths and stiffnesses vary (the kernels that
// read them per spring), and random pairs; with dampers when `damped`.
std::unique_ptr<Springs> irregularSprings(int n, bool damped) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  std::uniform_int_distribution<int> particle(0, n - 1);
  auto owned = std::make_unique<Springs>();  // Springs holds a lock: not movable
  Springs& springs = *owned;
  const auto c = [&] { return damped ? 0.2 * u(rng) : 0.0; };
  for (int i = 0; i + 1 < n; ++i)
    springs.add(i, i + 1, 0.01 * u(rng), 30.0 * u(rng), SpringKind::kOther, c());
  for (int k = 0; k < n; ++k) {
    const int a = particle(rng), b = particle(rng);
    if (a != b) springs.add(a, b, 0.3 * u(rng), 10.0 * u(rng), SpringKind::kOther, c());
  }
  return owned;
}

// x with every coordinate moved by up to ±amplitude (seeded).
Eigen::Matrix3Xd jitter(Eigen::Matrix3Xd x, unsigned seed, double amplitude) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] += u(rng);
  return x;
}

struct Results {
  std::vector<Eigen::Matrix3Xd> forces;
  State stepped;
  std::vector<int> iterations;
  State rk4;
};

// What the kernels compute with the clone in use.
Results compute() {
  Results r;
  // The classic cloth's springs have no dampers, the default cloth's have; every run of both
  // is uniform. 40 × 40: runs longer than a chunk of 512 springs, and remainders.
  for (const ClothParams& base : {ClothParams::classic(), ClothParams{}}) {
    ClothParams p = base;
    p.n = 40;
    const ClothSystem cloth(p);
    const Eigen::Matrix3Xd x = jitter(positions(cloth.state()), 3, 0.05);
    const Eigen::Matrix3Xd v = jitter(Eigen::Matrix3Xd::Zero(3, x.cols()), 4, 1.0);
    r.forces.push_back(springForces(*cloth.find<Springs>(), x, v));
  }
  for (bool damped : {false, true}) {
    const int n = 1000;
    const std::unique_ptr<Springs> owned = irregularSprings(n, damped);
    const Springs& springs = *owned;
    const Eigen::Matrix3Xd x = jitter(Eigen::Matrix3Xd::Zero(3, n), 6, 1.0);
    const Eigen::Matrix3Xd v = jitter(Eigen::Matrix3Xd::Zero(3, n), 7, 1.0);
    r.forces.push_back(springForces(springs, x, v));
  }
  // Implicit Euler on a swinging cloth: the dot products, the solution and direction updates,
  // the preconditioner and the block-matrix products.
  ClothParams p;
  p.n = 20;
  ClothSystem cloth(p);
  cloth.swing().start(0.0);
  ImplicitEuler stepper;
  for (int k = 0; k < 10; ++k) {
    stepper.takeStep(cloth, 1.0 / 30);
    cloth.projectState();
    r.iterations.push_back(stepper.lastStep().linearIterations);
  }
  r.stepped = cloth.state();
  // RK4 on the 15 × 15 default cloth (dampers, strain limit) and the classic one (neither).
  for (const ClothParams& base : {ClothParams{}, ClothParams::classic()}) {
    ClothParams q = base;
    q.n = 15;
    ClothSystem small(q);
    RK4 rk4;
    for (int k = 0; k < 20; ++k) {
      rk4.takeStep(small, 0.005);
      small.projectState();
    }
    r.rk4.conservativeResize(r.rk4.size() + small.state().size());
    r.rk4.tail(small.state().size()) = small.state();
  }
  return r;
}

class KernelClones : public ::testing::TestWithParam<KernelClone> {};

TEST_P(KernelClones, SameBitsAsTheBaseline) {
  const KernelClone clone = GetParam();
  if (!A3_KERNEL_CLONES_BUILT)
    GTEST_SKIP() << "this build has no " << kernelCloneName(clone)
                 << " clone (the clones are built by GCC on x86-64 Linux)";
  if (!kernelCloneAvailable(clone))
    GTEST_SKIP() << "this machine cannot run the " << kernelCloneName(clone) << " clone (it needs "
                 << (clone == KernelClone::kV4 ? "AVX-512" : "AVX2 and FMA") << ")";
  Results baseline, cloned;
  {
    const CloneChoice choice(KernelClone::kBaseline);
    baseline = compute();
  }
  {
    const CloneChoice choice(clone);
    ASSERT_EQ(kernelClone(), clone);
    cloned = compute();
  }
  ASSERT_EQ(cloned.forces.size(), baseline.forces.size());
  for (std::size_t k = 0; k < baseline.forces.size(); ++k)
    EXPECT_TRUE(cloned.forces[k] == baseline.forces[k]) << "spring forces, case " << k;
  EXPECT_GT(baseline.iterations.back(), 0);
  EXPECT_EQ(cloned.iterations, baseline.iterations);
  EXPECT_TRUE(cloned.stepped == baseline.stepped) << "implicit Euler's steps";
  EXPECT_TRUE(cloned.rk4 == baseline.rk4) << "RK4's steps";
}

INSTANTIATE_TEST_SUITE_P(Clones, KernelClones,
                         ::testing::Values(KernelClone::kV4, KernelClone::kV3),
                         [](const auto& info) { return std::string(kernelCloneName(info.param)); });

TEST(KernelClone, OnlyAnAvailableCloneCanBeChosen) {
  const KernelClone before = kernelClone();
  EXPECT_TRUE(kernelCloneAvailable(KernelClone::kBaseline));
  for (KernelClone clone : {KernelClone::kBaseline, KernelClone::kV3, KernelClone::kV4}) {
    EXPECT_EQ(setKernelClone(clone), kernelCloneAvailable(clone)) << kernelCloneName(clone);
    EXPECT_EQ(kernelClone(), kernelCloneAvailable(clone) ? clone : KernelClone::kBaseline)
        << kernelCloneName(clone);
    setKernelClone(KernelClone::kBaseline);
  }
  setKernelClone(before);
}

// ctest runs this with A3_KERNEL=baseline (tests/CMakeLists.txt): the kernels then start with
// the baseline even where a better clone is available.
TEST(KernelClone, TheEnvironmentChoosesTheFirstClone) {
  const char* env = std::getenv("A3_KERNEL");
  if (!env) GTEST_SKIP() << "A3_KERNEL is not set";
  for (KernelClone clone : {KernelClone::kBaseline, KernelClone::kV3, KernelClone::kV4}) {
    if (std::strcmp(env, kernelCloneName(clone)) != 0) continue;
    if (!kernelCloneAvailable(clone)) GTEST_SKIP() << "A3_KERNEL names a clone not available";
    EXPECT_EQ(kernelClone(), clone);
    return;
  }
  FAIL() << "A3_KERNEL=" << env << " is none of v4, v3, baseline";
}

}  // namespace
}  // namespace a3
