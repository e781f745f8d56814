// Self-collision (a3/self_collision.h): the broad phase against all pairs, the collision
// primitives against exact cases, momentum kept by the response, the heap scene free of
// intersections after every step (and not without the effect), and the same heap bit for bit
// with any thread count.

#include "projections/self_collision.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "projections/collision_geometry.h"
#include "projections/spatial_hash.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
#include "systems/cloth_system.h"
#include "thread_limit.h"
#include "triangle_intersection.h"

namespace a3 {
namespace {

using Eigen::Vector3d;

TEST(SpatialHash, FindsTheSamePairsAsAllPairsOnRandomBoxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> where(-1.0, 1.0), size(0.0, 0.2);
  for (int trial = 0; trial < 20; ++trial) {
    const int count = 50 + 40 * trial;
    std::vector<SpatialHash::Box> boxes(count);
    double largest = 0;
    for (auto& b : boxes) {
      const Vector3d lo(where(rng), where(rng), where(rng));
      b = SpatialHash::Box(lo, lo + Vector3d(size(rng), size(rng), size(rng)));
      largest = std::max(largest, b.sizes().maxCoeff());
    }
    SpatialHash hash(count);
    hash.build(boxes.data(), count, 1.001 * largest);
    std::multiset<std::pair<int, int>> found;
    for (int i = 0; i < count; ++i)
      hash.query(boxes[i], [&](int j) {
        if (j > i) found.insert({i, j});
      });
    std::multiset<std::pair<int, int>> all;
    for (int i = 0; i < count; ++i)
      for (int j = i + 1; j < count; ++j)
        if (boxes[i].intersects(boxes[j])) all.insert({i, j});
    EXPECT_EQ(found, all) << "trial " << trial;  // each pair once, none missed, none extra
  }
}

TEST(CollisionGeometry, ClosestPointOnATriangleInEachRegion) {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(closestOnTriangle(Vector3d(0.2, 0.3, 5), a, b, c).isApprox(Vector3d(0.5, 0.2, 0.3)));
  EXPECT_TRUE(closestOnTriangle(Vector3d(-1, -1, 1), a, b, c).isApprox(Vector3d(1, 0, 0)));
  EXPECT_TRUE(closestOnTriangle(Vector3d(0.25, -2, 0), a, b, c).isApprox(Vector3d(0.75, 0.25, 0)));
  // Beyond the hypotenuse: the foot at (0.5, 0.5), halfway from b to c.
  EXPECT_TRUE(closestOnTriangle(Vector3d(1, 1, 0), a, b, c).isApprox(Vector3d(0, 0.5, 0.5)));
}

TEST(CollisionGeometry, ClosestPointsOfCrossingAndParallelSegments) {
  const Eigen::Vector2d st = closestOnSegments(Vector3d(-1, 0, 0), Vector3d(1, 0, 0),
                                               Vector3d(0.5, -1, 1), Vector3d(0.5, 3, 1));
  EXPECT_NEAR(st[0], 0.75, 1e-15);
  EXPECT_NEAR(st[1], 0.25, 1e-15);
  // Parallel, overlapping on x in [0.5, 1]: any closest pair is 1 apart.
  const Vector3d p1(0, 0, 0), q1(1, 0, 0), p2(0.5, 1, 0), q2(2, 1, 0);
  const Eigen::Vector2d u = closestOnSegments(p1, q1, p2, q2);
  EXPECT_NEAR(((p1 + u[0] * (q1 - p1)) - (p2 + u[1] * (q2 - p2))).norm(), 1.0, 1e-15);
}

TEST(CollisionGeometry, AVertexThroughATriangleAtAKnownTime) {
  // The vertex falls from z = 1 to z = -3 through the resting triangle at (0.2, 0.2): it meets
  // it at t = 1/4, barycentrics (0.6, 0.2, 0.2), normal +z (the side it came from).
  const Vector3d x0[4] = {{0.2, 0.2, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Vector3d x1[4] = {{0.2, 0.2, -3}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const auto hit = vertexTriangleImpact(x0, x1, 1e-9);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 0.25, 1e-14);
  EXPECT_TRUE(hit->w.isApprox(Eigen::Vector4d(1, -0.6, -0.2, -0.2), 1e-12));
  EXPECT_TRUE(hit->n.isApprox(Vector3d(0, 0, 1), 1e-12));
  // The triangle rising to meet a resting vertex: z_tri(t) = -1 + 2t meets z = 0.5 at 3/4.
  const Vector3d y0[4] = {{0.1, 0.1, 0.5}, {0, 0, -1}, {1, 0, -1}, {0, 1, -1}};
  const Vector3d y1[4] = {{0.1, 0.1, 0.5}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  const auto rise = vertexTriangleImpact(y0, y1, 1e-9);
  ASSERT_TRUE(rise.has_value());
  EXPECT_NEAR(rise->t, 0.75, 1e-14);
  EXPECT_TRUE(rise->n.isApprox(Vector3d(0, 0, 1), 1e-12));
}

TEST(CollisionGeometry, AVertexPassingBesideATriangleMisses) {
  const Vector3d x0[4] = {{0.8, 0.8, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Vector3d x1[4] = {{0.8, 0.8, -1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_FALSE(vertexTriangleImpact(x0, x1, 1e-9).has_value());  // crosses the plane outside
  const Vector3d y1[4] = {{0.2, 0.2, 0.1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Vector3d y0[4] = {{0.2, 0.2, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_FALSE(vertexTriangleImpact(y0, y1, 1e-9).has_value());  // stops short of it
}

TEST(CollisionGeometry, CrossingEdgesMeetAtAKnownTimeAndPlace) {
  // Edge along x at z = 1 - 2t; edge along y at rest in z = 0: they meet at t = 1/2, at
  // x = 0.3 (s = 0.65 of the first) and y = 0.5 (t = 0.75 of the second).
  const Vector3d x0[4] = {{-1, 0.5, 1}, {1, 0.5, 1}, {0.3, -1, 0}, {0.3, 1, 0}};
  const Vector3d x1[4] = {{-1, 0.5, -1}, {1, 0.5, -1}, {0.3, -1, 0}, {0.3, 1, 0}};
  const auto hit = edgeEdgeImpact(x0, x1, 1e-9);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 0.5, 1e-14);
  EXPECT_TRUE(hit->w.isApprox(Eigen::Vector4d(0.35, 0.65, -0.25, -0.75), 1e-12));
  EXPECT_NEAR(std::abs(hit->n.z()), 1.0, 1e-12);
  EXPECT_GT(hit->n.z(), 0);  // the first edge started above
  // Shifted along x past the second edge's end: the lines cross, the segments do not.
  const Vector3d y0[4] = {{-1, 2.5, 1}, {1, 2.5, 1}, {0.3, -1, 0}, {0.3, 1, 0}};
  const Vector3d y1[4] = {{-1, 2.5, -1}, {1, 2.5, -1}, {0.3, -1, 0}, {0.3, 1, 0}};
  EXPECT_FALSE(edgeEdgeImpact(y0, y1, 1e-9).has_value());
}

TEST(CollisionGeometry, ParallelEdgesMeetOnlyWhenTheyTouch) {
  // Two parallel edges stay coplanar (f ≡ 0): the first moves from y = 1 to y = -1 through the
  // second at y = 0, overlapping it on x in [0.5, 1]; they meet at t = 1/2.
  const Vector3d x0[4] = {{0, 1, 0}, {1, 1, 0}, {0.5, 0, 0}, {2, 0, 0}};
  const Vector3d x1[4] = {{0, -1, 0}, {1, -1, 0}, {0.5, 0, 0}, {2, 0, 0}};
  double times[3];
  EXPECT_EQ(coplanarTimes(x0, x1, times), -1);
  const auto hit = edgeEdgeImpact(x0, x1, 1e-9);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 0.5, 1e-14);
  EXPECT_TRUE(hit->n.isApprox(Vector3d(0, 1, 0), 1e-12));
  // Not overlapping along x (the first ends at x = 1, the second starts at 1.5): a miss.
  const Vector3d y0[4] = {{0, 1, 0}, {1, 1, 0}, {1.5, 0, 0}, {2, 0, 0}};
  const Vector3d y1[4] = {{0, -1, 0}, {1, -1, 0}, {1.5, 0, 0}, {2, 0, 0}};
  EXPECT_FALSE(edgeEdgeImpact(y0, y1, 1e-9).has_value());
}

TEST(CollisionGeometry, TheCoplanarityCubicHasItsThreeRoots) {
  // x_3 moves along z from -1 to 1 while the others rest: f(t) ∝ z(t) = -1 + 2t, one root at
  // 1/2. Then random motions: at each root found f vanishes, and no sign change of f on a fine
  // grid is missed.
  const Vector3d x0[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, -1}};
  const Vector3d x1[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1}};
  double times[3];
  ASSERT_EQ(coplanarTimes(x0, x1, times), 1);
  EXPECT_NEAR(times[0], 0.5, 1e-15);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int rootsSeen = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Vector3d a[4], b[4];
    for (int k = 0; k < 4; ++k) {
      a[k] = Vector3d(u(rng), u(rng), u(rng));
      b[k] = Vector3d(u(rng), u(rng), u(rng));
    }
    const int m = coplanarTimes(a, b, times);
    ASSERT_GE(m, 0);
    for (int r = 0; r < m; ++r) {
      Vector3d x[4];
      for (int k = 0; k < 4; ++k) x[k] = a[k] + times[r] * (b[k] - a[k]);
      // At a root the volume vanishes to round-off.
      EXPECT_LT(std::abs((x[1] - x[0]).cross(x[2] - x[0]).dot(x[3] - x[0])), 1e-12);
      if (r > 0) {
        EXPECT_LT(times[r - 1], times[r]);
      }
    }
    // Sign changes of f on a fine grid are each bracketed by a root found.
    auto f = [&](double t) {
      Vector3d x[4];
      for (int k = 0; k < 4; ++k) x[k] = a[k] + t * (b[k] - a[k]);
      return (x[1] - x[0]).cross(x[2] - x[0]).dot(x[3] - x[0]);
    };
    int changes = 0;
    for (int g = 0; g < 1000; ++g) changes += (f(g / 1000.0) < 0) != (f((g + 1) / 1000.0) < 0);
    EXPECT_GE(m, changes) << "trial " << trial;
    rootsSeen += m;
  }
  EXPECT_GT(rootsSeen, 50);
}

/// Σ m v over the particles.
Vector3d momentum(const MechanicalSystem& s) {
  const ConstPoints v = velocities(s.state());
  Vector3d p = Vector3d::Zero();
  for (int i = 0; i < s.particleCount(); ++i) p += s.masses()[i] * v.col(i);
  return p;
}

TEST(SelfCollision, KeepsLinearMomentumOfAFoldedSheetThrownOntoItself) {
  // A sheet folded in two (layers 0.1 apart, along y), its halves thrown at each other at
  // 3 m/s with a common drift; no gravity, no drag, no floor: only internal forces and the
  // self-collision act, so Σ m v stays what it was to round-off. (No strain limit: its averaged
  // corrections do not keep the momentum.)
  ClothParams p;
  p.n = 12;
  p.gravity = 0;
  p.drag = 0;
  p.strainLimit.reset();
  p.pins = std::vector<std::array<int, 2>>{};
  auto cloth = std::make_unique<ClothSystem>(p);
  State X = cloth->state();
  Points x = positions(X), v = velocities(X);
  const double spacing = p.width / (p.n - 1);
  for (int i = 0; i < p.n; ++i)
    for (int j = 0; j < p.n; ++j) {
      const int k = cloth->indexOf(i, j);
      const bool upper = i >= p.n / 2;
      // Row i of the lower half at z = i·spacing; the upper half folded back over it.
      const double z = upper ? (p.n - 1 - i) * spacing : i * spacing;
      x.col(k) = Vector3d(j * spacing, upper ? 0.1 : 0.0, z);
      v.col(k) = Vector3d(0.4, upper ? -3.0 : 3.0, -0.2);
    }
  cloth->setState(X, 0);
  const SelfCollision& sc = cloth->addProjection(std::make_unique<SelfCollision>(
      cloth->surface(), cloth->inverseMasses(), SelfCollisionParams{}));
  const Vector3d p0 = momentum(*cloth);
  Simulation sim(std::move(cloth), findStepper('r')->make(), 0.005);
  const auto& sys = static_cast<const MechanicalSystem&>(sim.system());
  int active = 0;
  for (int step = 0; step < 100; ++step) {
    ASSERT_TRUE(sim.step()) << sim.divergence().value_or("");
    const SelfCollision::Stats s = sc.lastStats();
    active += s.proximity + s.impacts + s.frozen;
    EXPECT_LT((momentum(sys) - p0).norm(), 1e-12 * (1 + p0.norm())) << "step " << step;
  }
  EXPECT_GT(active, 0);  // the response did act
}

/// Triangles of the surface that share a vertex.
bool adjacent(const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) return true;
  return false;
}

/// The number of pairs of triangles sharing no vertex that intersect, each pair tested (boxes
/// first only to save time: disjoint boxes cannot intersect).
int intersectingPairs(const Eigen::Matrix3Xd& x, const std::vector<Eigen::Vector3i>& tris) {
  int count = 0;
  for (std::size_t a = 0; a < tris.size(); ++a) {
    Vector3d p[3];
    Eigen::AlignedBox3d pa;
    for (int k = 0; k < 3; ++k) pa.extend(p[k] = x.col(tris[a][k]));
    for (std::size_t b = a + 1; b < tris.size(); ++b) {
      if (adjacent(tris[a], tris[b])) continue;
      Vector3d q[3];
      Eigen::AlignedBox3d qb;
      for (int k = 0; k < 3; ++k) qb.extend(q[k] = x.col(tris[b][k]));
      if (!pa.intersects(qb)) continue;
      count += test::trianglesIntersect(p, q);
    }
  }
  return count;
}

int intersectingPairs(const MechanicalSystem& s) {
  return intersectingPairs(positions(s.state()), s.surface());
}

/// The smallest distance of a vertex to a triangle it is not a corner of, over all of them.
double closestApproach(const MechanicalSystem& s) {
  const ConstPoints x = positions(s.state());
  double best = INFINITY;
  for (const Eigen::Vector3i& t : s.surface())
    for (int i = 0; i < x.cols(); ++i) {
      if (t[0] == i || t[1] == i || t[2] == i) continue;
      const Vector3d b = closestOnTriangle(x.col(i), x.col(t[0]), x.col(t[1]), x.col(t[2]));
      best = std::min(
          best, (x.col(i) - b[0] * x.col(t[0]) - b[1] * x.col(t[1]) - b[2] * x.col(t[2])).norm());
    }
  return best;
}

#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
// Sanitized or unoptimized builds: the first 3 s (the fall, the landing and the first folds),
// every 5th step.
constexpr int kCheckEvery = 5;
constexpr double kHeapSeconds = 3.0;
#else
constexpr int kCheckEvery = 1;
constexpr double kHeapSeconds = 10.0;
#endif

/// After every step of scene `name`'s first kHeapSeconds (with its own solver and step): no two
/// of its triangles sharing no vertex intersect, and every vertex ends each step at least a
/// tenth of the thickness from any triangle it is not a corner of (the proximity pass restores
/// the full thickness; an impact answered in a step leaves a tenth of it).
void expectNoSelfIntersection(const std::string& name) {
  const SceneSpec spec = findScene(name)->spec({});
  const auto* params = spec.find<SelfCollisionParams>();
  ASSERT_NE(params, nullptr) << name;
  Scene scene = buildScene(spec);
  Simulation sim(std::move(scene.system), findStepper(scene.solver)->make(), scene.stepSize);
  auto& sys = static_cast<MechanicalSystem&>(sim.system());
  const long steps = std::lround(kHeapSeconds / scene.stepSize);
  const auto* sc = sys.findProjection<SelfCollision>();
  ASSERT_NE(sc, nullptr);
  double closest = INFINITY;
  for (long k = 1; k <= steps; ++k) {
    ASSERT_TRUE(sim.step()) << name << ": " << sim.divergence().value_or("");
    ASSERT_FALSE(sc->lastStats().overloaded) << name << ", step " << k;
    if (k % kCheckEvery) continue;
    ASSERT_EQ(intersectingPairs(sys), 0) << name << ", step " << k;
    if (k % 10 == 0) closest = std::min(closest, closestApproach(sys));
  }
  EXPECT_GE(closest, 0.1 * params->thickness * (1 - 1e-9)) << name;
}

/// The same scene without its selfCollision effect: some pair of triangles intersects within
/// its first 10 s.
void expectSelfIntersectionWithout(const std::string& name) {
  SceneSpec spec = findScene(name)->spec({});
  spec.remove<SelfCollisionParams>();
  Scene scene = buildScene(spec);
  Simulation sim(std::move(scene.system), findStepper(scene.solver)->make(), scene.stepSize);
  const auto& sys = static_cast<const MechanicalSystem&>(sim.system());
  // Up to 10 s in every build, checked after each step: the run stops at the first crossing
  // (the flag's comes after 3 s, beyond a sanitized build's kHeapSeconds).
  int worst = 0;
  for (long k = 1; k <= std::lround(10.0 / scene.stepSize) && worst == 0; ++k) {
    ASSERT_TRUE(sim.step()) << name << ": " << sim.divergence().value_or("");
    worst = intersectingPairs(sys);
  }
  EXPECT_GT(worst, 0) << name;
}

TEST(SelfCollision, TheHeapNeverIntersectsItselfOverTenSeconds) {  // 3 s when sanitized
  expectNoSelfIntersection("heap");
}

TEST(SelfCollision, TheDrapeNeverIntersectsItselfOverTenSeconds) {  // 3 s when sanitized
  expectNoSelfIntersection("drape");
}

TEST(SelfCollision, TheDrapeOfTrianglesNeverIntersectsItselfOverTenSeconds) {  // 3 s sanitized
  expectNoSelfIntersection("drape-bw");
}

TEST(SelfCollision, WithoutItTheHeapTheDrapeAndTheFlagPassThroughThemselves) {
  expectSelfIntersectionWithout("heap");
  expectSelfIntersectionWithout("drape");
  expectSelfIntersectionWithout("flag");
}

TEST(SelfCollision, TheFlagNeverIntersectsItselfOverTenSeconds) {  // 3 s when sanitized
  expectNoSelfIntersection("flag");
}

TEST(SelfCollision, TheFlagOfTrianglesNeedsNoneItNeverFoldsThroughItself) {
  // flag-bw has no selfCollision effect: over 10 s (3 s sanitized) of its gusts no two of its
  // triangles intersect. Were they to, it would need the effect, as the spring flag does.
  const SceneSpec spec = findScene("flag-bw")->spec({});
  ASSERT_EQ(spec.find<SelfCollisionParams>(), nullptr);
  Scene scene = buildScene(spec);
  Simulation sim(std::move(scene.system), findStepper(scene.solver)->make(), scene.stepSize);
  const auto& sys = static_cast<const MechanicalSystem&>(sim.system());
  for (long k = 1; k <= std::lround(kHeapSeconds / scene.stepSize); ++k) {
    ASSERT_TRUE(sim.step()) << sim.divergence().value_or("");
    if (k % kCheckEvery == 0) {
      ASSERT_EQ(intersectingPairs(sys), 0) << "step " << k;
    }
  }
}

TEST(SelfCollision, AnyStepFromAFlatSheetEndsFreeOfIntersectionsWithMomentumKept) {
  // The flat 6 x 6 sheet moved in one step by random displacements as large as its spacing:
  // many pairs cross. With one round of response the fallback has to act; whatever it does,
  // the end has no intersecting pair of triangles, and Σ m v is what it was.
  ClothParams p;
  p.n = 6;
  p.pins = std::vector<std::array<int, 2>>{};
  const ClothSystem cloth(p);
  const double spacing = p.width / (p.n - 1);
  const SelfCollisionParams params{0.1 * spacing, 1};
  SelfCollision sc(cloth.surface(), cloth.inverseMasses(), params);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-spacing, spacing);
  const Eigen::Matrix3Xd start = positions(cloth.state());
  int frozen = 0, tangled = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3Xd x = start, v(3, start.cols());
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      const Vector3d d(u(rng), 2 * u(rng), u(rng));
      x.col(i) += d;
      v.col(i) = d / 0.01;
    }
    const Vector3d before = v * cloth.masses();
    tangled += intersectingPairs(x, cloth.surface()) > 0;
    sc.project(Points(x.data(), 3, x.cols()), Points(v.data(), 3, v.cols()),
               ConstPoints(start.data(), 3, start.cols()), 0, 0.01);
    frozen += sc.lastStats().frozen;
    ASSERT_EQ(intersectingPairs(x, cloth.surface()), 0) << "trial " << trial;
    EXPECT_LT((v * cloth.masses() - before).norm(), 1e-12 * (1 + before.norm())) << trial;
  }
  EXPECT_GT(tangled, 0);  // some of the unprojected ends intersect
  EXPECT_GT(frozen, 0);   // the fallback was reached
}

TEST(SelfCollision, GivesUpOnAClothThatHasBlownUpInsteadOfTestingAllPairs) {
  // A 51 x 51 sheet whose particles have flown apart at random over 100 m within the step: every
  // box overlaps nearly every other, and all pairs would be some 40 million exact tests. The
  // projection stops at its budget (64 candidates per vertex and edge a projection) and says so.
  ClothParams p;
  p.n = 51;
  p.pins = std::vector<std::array<int, 2>>{};
  const ClothSystem cloth(p);
  SelfCollision sc(cloth.surface(), cloth.inverseMasses(), SelfCollisionParams{0.005, 4});
  const Eigen::Matrix3Xd start = positions(cloth.state());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-50, 50);
  Eigen::Matrix3Xd x = start, v = Eigen::Matrix3Xd::Zero(3, start.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i) x.col(i) = Vector3d(u(rng), u(rng), u(rng));
  sc.project(Points(x.data(), 3, x.cols()), Points(v.data(), 3, v.cols()),
             ConstPoints(start.data(), 3, start.cols()), 0, 0.01);
  const SelfCollision::Stats stats = sc.lastStats();
  EXPECT_TRUE(stats.overloaded);
  const long elements = static_cast<long>(x.cols() + sc.edges().size());
  EXPECT_LE(stats.candidates, 64 * elements + 1);
  EXPECT_TRUE(x.allFinite());
}

TEST(SelfCollision, AThicknessBeyondTheStartingClothsGapsIsRefused) {
  // The heap's flat 15 x 15 cloth: a vertex is nearest to the triangles of the next cells, at
  // spacing / sqrt 2 (the diagonal's midpoint); a layer that thick would push it apart.
  SceneSpec spec = findScene("heap")->spec({});
  const double spacing = 2.0 / 14;
  for (double thickness : {5.02, spacing / std::sqrt(2.0) * (1 + 1e-9)}) {
    for (EffectSpec& e : spec.effects)
      if (auto* p = std::any_cast<SelfCollisionParams>(&e.params)) p->thickness = thickness;
    try {
      buildScene(spec);
      ADD_FAILURE() << "thickness " << thickness << " was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      const std::string head = "selfCollision: thickness: found ";
      ASSERT_EQ(what.find(head), 0u) << what;
      const std::size_t at = what.find("expected less than ");
      ASSERT_NE(at, std::string::npos) << what;
      EXPECT_NEAR(std::stod(what.substr(at + 19)), spacing / std::sqrt(2.0), 1e-5) << what;
    }
  }
  for (EffectSpec& e : spec.effects)
    if (auto* p = std::any_cast<SelfCollisionParams>(&e.params))
      p->thickness = 0.99 * spacing / std::sqrt(2.0);
  EXPECT_NO_THROW(buildScene(spec));
}

TEST(SelfCollision, PinnedParticlesNeverMove) {
  // Two vertices of a tiny mesh, one pinned, closer than the thickness to each other's
  // triangles: only the free side moves.
  std::vector<Eigen::Vector3i> tris = {{0, 1, 2}, {3, 4, 5}};
  Eigen::VectorXd w(6);
  w << 0, 0, 0, 1, 1, 1;  // the lower triangle is pinned
  SelfCollision sc(tris, w, SelfCollisionParams{0.1, 4});
  Eigen::Matrix3Xd x(3, 6), v = Eigen::Matrix3Xd::Zero(3, 6), start(3, 6);
  x << 0, 1, 0, 0.2, 1.2, 0.2,  //
      0, 0, 1, 0.2, 0.2, 1.2,   //
      0, 0, 0, -0.05, -0.05, 0.05;
  start = x;
  start.row(2).rightCols(3).array() += 0.5;  // the upper triangle came down from above
  const Eigen::Matrix3Xd before = x;
  sc.project(Points(x.data(), 3, 6), Points(v.data(), 3, 6), ConstPoints(start.data(), 3, 6), 0,
             0.01);
  EXPECT_EQ(x.leftCols(3), before.leftCols(3));
  EXPECT_GT((x.rightCols(3) - before.rightCols(3)).norm(), 0);
}

/// The heap at 61 x 61 (RK4, h = 0.0025; enough particles for the springs' evaluation to split
/// over 3 threads), dropped from 0.1 m instead of 2 m so that it buckles onto itself (from about
/// step 160) within its first 180 steps, on `threads` threads: the end state.
State heapAfterLanding(int threads) {
  const ThreadLimit limit(threads);
  SceneOptions o;
  o.clothSize = 61;
  SceneSpec spec = findScene("heap")->spec(o);
  spec.system.get_if<ClothParams>()->origin.y() = 1.6;
  Scene scene = buildScene(spec);
  Simulation sim(std::move(scene.system), findStepper('r')->make(), 0.0025);
  const SelfCollision* sc =
      static_cast<MechanicalSystem&>(sim.system()).findProjection<SelfCollision>();
  int contacts = 0;
  for (int step = 0; step < 180; ++step) {
    EXPECT_TRUE(sim.step()) << sim.divergence().value_or("");
    contacts += sc->lastStats().proximity + sc->lastStats().impacts;
  }
  EXPECT_GT(contacts, 0);  // the self-collision acted
  return sim.system().state();
}

TEST(SelfCollision, TheHeapEndsBitForBitTheSameWithOneTwoOrThreeThreads) {
  const State one = heapAfterLanding(1);
  for (int threads : {2, 3}) {
    const State many = heapAfterLanding(threads);
    ASSERT_EQ(many.size(), one.size());
    EXPECT_EQ(0, std::memcmp(many.data(), one.data(), sizeof(double) * one.size()))
        << threads << " threads: max difference " << (many - one).cwiseAbs().maxCoeff();
  }
}

}  // namespace
}  // namespace a3
