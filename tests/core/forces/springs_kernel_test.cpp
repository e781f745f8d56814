// The vectorized spring kernel: the same forces as the textbook loop, and the same bits
// however the particles are cut into ranges and from one evaluation to the next.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "forces/springs.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

Eigen::Matrix3Xd crumpled(const ClothSystem& cloth, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  Eigen::Matrix3Xd x = positions(cloth.state());
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] += u(rng);
  return x;
}

Eigen::Matrix3Xd kernelForces(const Springs& springs, const Eigen::Matrix3Xd& x) {
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  const ConstPoints cx(x.data(), 3, x.cols());
  springs.addForces(cx, cx, 0.0, Points(f.data(), 3, f.cols()));
  return f;
}

// F_i = -k (1 - r/|d|) d, F_j = -F_i, spring by spring in index order.
Eigen::Matrix3Xd textbookForces(const Springs& springs, const Eigen::Matrix3Xd& x) {
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  for (int s = 0; s < springs.size(); ++s) {
    const Eigen::Vector3d d = x.col(springs.first(s)) - x.col(springs.second(s));
    const Eigen::Vector3d fi = -springs.stiffness(s) * (1.0 - springs.restLength(s) / d.norm()) * d;
    f.col(springs.first(s)) += fi;
    f.col(springs.second(s)) -= fi;
  }
  return f;
}

TEST(SpringKernel, MatchesTheTextbookLoop) {
  for (int n : {2, 3, 7, 40}) {
    ClothParams p = ClothParams::classic();
    p.n = n;
    const ClothSystem cloth(p);
    const Springs& springs = *cloth.find<Springs>();
    const Eigen::Matrix3Xd x = crumpled(cloth, 5 + n);
    const Eigen::Matrix3Xd f = kernelForces(springs, x);
    const Eigen::Matrix3Xd g = textbookForces(springs, x);
    // Only the order of the sums differs: a few ulps of the largest spring force per particle.
    EXPECT_LT((f - g).cwiseAbs().maxCoeff(), 1e-13 * g.cwiseAbs().maxCoeff() * 12) << "n=" << n;
  }
}

TEST(SpringKernel, SpringsAddedInAnyOrderGiveTheSameForces) {
  // The plan groups springs into runs whatever order they were added in.
  Springs forward, backward;
  const int n = 30;
  for (int i = 0; i + 1 < n; ++i) forward.add(i, i + 1, 0.1, 5.0 + i, SpringKind::kOther);
  for (int i = n - 2; i >= 0; --i) backward.add(i, i + 1, 0.1, 5.0 + i, SpringKind::kOther);
  Eigen::Matrix3Xd x(3, n);
  for (int i = 0; i < n; ++i) x.col(i) = Eigen::Vector3d(0.13 * i, std::sin(i), 0.01 * i * i);
  EXPECT_LT((kernelForces(forward, x) - kernelForces(backward, x)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((kernelForces(forward, x) - textbookForces(forward, x)).cwiseAbs().maxCoeff(), 1e-12);
}

// Repeated evaluations give the same bits (the scratch of one leaves nothing behind for the next).
// Springs::addForces is serial whatever the thread limit: the split over threads is
// MechanicalSystem's, tested in threaded_evalf_test.cpp, and the cut into ranges below.
TEST(SpringKernel, SameBitsForEveryEvaluation) {
  ClothParams p = ClothParams::classic();
  p.n = 128;
  const ClothSystem cloth(p);
  const Springs& springs = *cloth.find<Springs>();
  const Eigen::Matrix3Xd x = crumpled(cloth, 3);
  const Eigen::Matrix3Xd one = kernelForces(springs, x);
  EXPECT_TRUE(one == kernelForces(springs, x)) << "two evaluations differ";
}

// The forces by ranges cut at `cuts`.
Eigen::Matrix3Xd rangeForces(const Springs& springs, const Eigen::Matrix3Xd& x,
                             const std::vector<int>& cuts) {
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  const ConstPoints cx(x.data(), 3, x.cols());
  const Points pf(f.data(), 3, f.cols());
  const int n = static_cast<int>(x.cols());
  std::vector<int> ends = cuts;
  ends.insert(ends.begin(), 0);
  ends.push_back(n);
  const int ranges = static_cast<int>(ends.size()) - 1;
  // Backwards, so that no range relies on another's forces or scratch being there first.
  for (int r = ranges; r > 0; --r) springs.addRangeForces(cx, cx, 0.0, pf, ends[r - 1], ends[r]);
  return f;
}

TEST(SpringKernel, SameBitsHoweverTheParticlesAreCutIntoRanges) {
  // 100 × 100: 10,000 particles, more than one cache band; cuts inside rows, on row ends,
  // next to a band's end, and empty ranges.
  ClothParams p = ClothParams::classic();
  p.n = 100;
  const ClothSystem cloth(p);
  const Springs& springs = *cloth.find<Springs>();
  const Eigen::Matrix3Xd x = crumpled(cloth, 7);
  const Eigen::Matrix3Xd whole = kernelForces(springs, x);
  const std::vector<std::vector<int>> cutsList = {
      {1}, {50}, {100}, {5000}, {8191}, {8193}, {9999}, {3333, 6667}, {17, 17, 4000, 9000}};
  for (const std::vector<int>& cuts : cutsList) {
    const Eigen::Matrix3Xd f = rangeForces(springs, x, cuts);
    EXPECT_TRUE(f == whole) << "cut at " << cuts.front() << " (" << cuts.size() << " cuts)";
  }
}

TEST(SpringKernel, AnySpringsSameBitsHoweverTheParticlesAreCutIntoRanges) {
  // Springs that are not a grid: runs with negative offsets (j < i), runs whose rest lengths
  // and stiffnesses vary, springs reaching across most of the particles, and random pairs.
  // Each range reads only positions within a spring's reach of it.
  const int n = 3000;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> particle(0, n - 1);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  Springs springs;
  for (int i = 0; i + 7 < n; ++i) springs.add(i + 7, i, 0.02, 40.0, SpringKind::kOther);
  for (int i = 0; i + 1 < n; ++i)
    springs.add(i, i + 1, 0.01 * u(rng), 30.0 * u(rng), SpringKind::kOther);
  springs.add(0, n - 1, 1.0, 5.0, SpringKind::kOther);
  springs.add(n - 2, 1, 1.0, 5.0, SpringKind::kOther);
  for (int k = 0; k < 2000; ++k) {
    const int a = particle(rng), b = particle(rng);
    if (a != b) springs.add(a, b, 0.3 * u(rng), 10.0 * u(rng), SpringKind::kOther);
  }
  Eigen::Matrix3Xd x(3, n);
  for (int i = 0; i < n; ++i) x.col(i) = Eigen::Vector3d(0.01 * i, std::sin(0.1 * i), 0.3 * u(rng));
  const Eigen::Matrix3Xd whole = kernelForces(springs, x);
  const Eigen::Matrix3Xd textbook = textbookForces(springs, x);
  EXPECT_LT((whole - textbook).cwiseAbs().maxCoeff(), 1e-12 * textbook.cwiseAbs().maxCoeff());
  const std::vector<std::vector<int>> cutsList = {
      {1}, {7}, {1500}, {2993}, {2999}, {1000, 2000}, {3, 3, 1200, 2996}};
  for (const std::vector<int>& cuts : cutsList) {
    const Eigen::Matrix3Xd f = rangeForces(springs, x, cuts);
    EXPECT_TRUE(f == whole) << "cut at " << cuts.front() << " (" << cuts.size() << " cuts)";
  }
}

TEST(SpringKernel, AddingASpringAfterAnEvaluationIsSeen) {
  Springs s;
  s.add(0, 1, 1.0, 10.0, SpringKind::kOther);
  Eigen::Matrix3Xd x(3, 3);
  x << 0, 2, 4, 0, 0, 0, 0, 0, 0;
  EXPECT_DOUBLE_EQ(kernelForces(s, x)(0, 2), 0.0);
  s.add(1, 2, 1.0, 10.0, SpringKind::kOther);
  // The new spring is stretched by 1: it pulls particle 2 back with k · 1 = 10.
  EXPECT_DOUBLE_EQ(kernelForces(s, x)(0, 2), -10.0);
}

// The forces summed in the order of the plan's runs before any are joined: the springs sorted
// by (offset, first particle, index), cut into runs of consecutive first particles, each run in
// chunks of 512 springs, a chunk's a-ends first, then its b-ends; each force computed as the
// kernels compute it. Joining short runs must not change a bit of this.
Eigen::Matrix3Xd runOrderForces(const Springs& springs, const Eigen::Matrix3Xd& x,
                                const Eigen::Matrix3Xd& v, bool damped) {
  const int m = springs.size();
  std::vector<int> order(m);
  for (int s = 0; s < m; ++s) order[s] = s;
  auto offset = [&](int s) { return springs.second(s) - springs.first(s); };
  std::sort(order.begin(), order.end(), [&](int s, int t) {
    if (offset(s) != offset(t)) return offset(s) < offset(t);
    if (springs.first(s) != springs.first(t)) return springs.first(s) < springs.first(t);
    return s < t;
  });
  const double tiny = 1e-12;
  auto force = [&](int s) {
    const Eigen::Index a = springs.first(s), b = springs.second(s);
    const double dx = x(0, a) - x(0, b), dy = x(1, a) - x(1, b), dz = x(2, a) - x(2, b);
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    double c;
    if (damped) {
      const double wd =
          (v(0, a) - v(0, b)) * dx + (v(1, a) - v(1, b)) * dy + (v(2, a) - v(2, b)) * dz;
      const double inv = 1.0 / std::max(len, tiny);
      const double restOverLen = len > tiny ? springs.restLength(s) * inv : 0.0;
      const double inv2 = len > tiny ? inv * inv : 0.0;
      c = -springs.stiffness(s) * (1.0 - restOverLen) - springs.damping(s) * wd * inv2;
    } else {
      const double ratio = springs.restLength(s) / std::max(len, tiny);
      const double restOverLen = len > tiny ? ratio : 0.0;
      c = -springs.stiffness(s) * (1.0 - restOverLen);
    }
    return Eigen::Vector3d(c * dx, c * dy, c * dz);
  };
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  std::vector<Eigen::Vector3d> g;
  for (int q = 0; q < m;) {
    int end = q + 1;  // the run [q, end)
    while (end < m && offset(order[end]) == offset(order[q]) &&
           springs.first(order[end]) == springs.first(order[end - 1]) + 1)
      ++end;
    for (int c = q; c < end; c += 512) {
      const int chunkEnd = std::min(end, c + 512);
      g.clear();
      for (int r = c; r < chunkEnd; ++r) g.push_back(force(order[r]));
      for (int r = c; r < chunkEnd; ++r) f.col(springs.first(order[r])) += g[r - c];
      for (int r = c; r < chunkEnd; ++r) f.col(springs.second(order[r])) -= g[r - c];
    }
    q = end;
  }
  return f;
}

TEST(SpringKernel, JoinedRunsKeepTheOrderOfTheSums) {
  // The cloth's runs of one row each are joined across the rows, small and large cloths, with
  // and without dampers; and springs that are not a grid (negative offsets, short runs with
  // gaps both smaller and larger than their offset).
  for (int n : {3, 7, 15, 40, 130}) {
    for (const ClothParams& base : {ClothParams::classic(), ClothParams{}}) {
      ClothParams p = base;
      p.n = n;
      const ClothSystem cloth(p);
      const Springs& springs = *cloth.find<Springs>();
      const Eigen::Matrix3Xd x = crumpled(cloth, 2 + n);
      const Eigen::Matrix3Xd v = crumpled(cloth, 3 + n) - positions(cloth.state());
      Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
      const ConstPoints cx(x.data(), 3, x.cols()), cv(v.data(), 3, v.cols());
      springs.addForces(cx, cv, 0.0, Points(f.data(), 3, f.cols()));
      const bool damped = p.damping != 0;
      EXPECT_TRUE(f == runOrderForces(springs, x, v, damped)) << "n=" << n << " damped " << damped;
    }
  }
  Springs springs;
  const int n = 400;
  for (int i = 0; i + 9 < n; ++i)
    if (i % 12 < 10) springs.add(i, i + 3, 0.05, 20.0, SpringKind::kOther);  // gaps of 2 < 3
  for (int i = 0; i + 9 < n; ++i)
    if (i % 5 < 4) springs.add(i, i + 5, 0.05, 20.0, SpringKind::kOther);  // runs of 4 < 5
  for (int i = 0; i + 9 < n; ++i)
    if (i % 8 < 6) springs.add(i + 2, i, 0.05, 20.0, SpringKind::kOther);  // offset -2
  for (int i = 0; i + 9 < n; ++i)
    if (i % 7 < 6) springs.add(i, i + 1, 0.05, 20.0 + i % 3, SpringKind::kOther);
  Eigen::Matrix3Xd x(3, n);
  for (int i = 0; i < n; ++i)
    x.col(i) = Eigen::Vector3d(0.01 * i, std::sin(0.1 * i), 0.001 * i * i);
  EXPECT_TRUE(kernelForces(springs, x) == runOrderForces(springs, x, x, false));
}

}  // namespace
}  // namespace a3
