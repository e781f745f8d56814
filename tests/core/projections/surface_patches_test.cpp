// Normal-cone culling of self-collision (a3/surface_patches.h): the patches cover the mesh in
// connected pieces; a sheet moved rigidly leaves nothing to test, a sheet folded onto itself or
// turned through itself within a step does; and the heap, the drape and the swinging cloth step
// bit for bit as they do with every pair tested.

#include "projections/surface_patches.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <vector>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "projections/self_collision.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

using Eigen::Vector3d;

/// The flat n x n sheet of the cloth scene (in the plane y = const, its normal along y).
ClothSystem sheet(int n) {
  ClothParams p;
  p.n = n;
  p.pins = std::vector<std::array<int, 2>>{};
  return ClothSystem(p);
}

std::vector<std::array<int, 2>> edgesOf(const std::vector<Eigen::Vector3i>& triangles) {
  std::set<std::array<int, 2>> edges;
  for (const Eigen::Vector3i& t : triangles)
    for (int q = 0; q < 3; ++q)
      edges.insert({std::min(t[q], t[(q + 1) % 3]), std::max(t[q], t[(q + 1) % 3])});
  return {edges.begin(), edges.end()};
}

/// Boxes of the triangles over the motion a -> b, grown by `pad`.
std::vector<SurfacePatches::Box> boxesOf(const std::vector<Eigen::Vector3i>& triangles,
                                         const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b,
                                         double pad) {
  std::vector<SurfacePatches::Box> boxes(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    boxes[t].setEmpty();
    for (int q = 0; q < 3; ++q) {
      boxes[t].extend(Vector3d(a.col(triangles[t][q])));
      boxes[t].extend(Vector3d(b.col(triangles[t][q])));
    }
    boxes[t].min().array() -= pad;
    boxes[t].max().array() += pad;
  }
  return boxes;
}

/// The patches left active by the motion a -> b, the boxes grown by half a thickness of 0.06.
int activeAfter(SurfacePatches& patches, const std::vector<Eigen::Vector3i>& triangles,
                const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  patches.update(ConstPoints(a.data(), 3, a.cols()), ConstPoints(b.data(), 3, b.cols()),
                 boxesOf(triangles, a, b, 0.03));
  return patches.activeCount();
}

TEST(SurfacePatches, CoverTheMeshInConnectedPiecesOfAboutTheSquareRootOfItsTriangles) {
  const ClothSystem cloth = sheet(33);
  const auto& tris = cloth.surface();
  const auto edges = edgesOf(tris);
  const SurfacePatches patches(tris, edges, static_cast<int>(cloth.inverseMasses().size()));
  const int T = static_cast<int>(tris.size()), P = patches.count();
  const int size = static_cast<int>(std::lround(std::sqrt(T)));  // 45 of 2048
  // Breadth-first pieces of √T triangles, a few left smaller where the pieces meet.
  EXPECT_GE(P, T / size);
  EXPECT_LE(P, 2 * T / size);
  std::vector<std::vector<int>> members(P);
  for (int t = 0; t < T; ++t) {
    ASSERT_GE(patches.ofTriangle(t), 0);
    ASSERT_LT(patches.ofTriangle(t), P);
    members[patches.ofTriangle(t)].push_back(t);
  }
  for (int p = 0; p < P; ++p) {  // connected through shared sides
    ASSERT_FALSE(members[p].empty()) << p;
    EXPECT_LE(static_cast<int>(members[p].size()), size) << p;
    std::set<int> reached{members[p][0]};
    for (bool grew = true; grew;) {
      grew = false;
      for (int t : members[p])
        for (int u : members[p])
          if (!reached.count(u) && reached.count(t) &&
              edgesOf({tris[t], tris[u]}).size() == 5) {  // they share a side
            reached.insert(u);
            grew = true;
          }
    }
    EXPECT_EQ(reached.size(), members[p].size()) << "patch " << p << " is in pieces";
  }
  // A vertex's and an edge's patch holds a triangle it belongs to.
  for (int i = 0; i < static_cast<int>(cloth.inverseMasses().size()); ++i) {
    const auto& m = members[patches.ofVertex(i)];
    EXPECT_TRUE(
        std::any_of(m.begin(), m.end(),
                    [&](int t) { return tris[t][0] == i || tris[t][1] == i || tris[t][2] == i; }))
        << "vertex " << i;
  }
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto& m = members[patches.ofEdge(static_cast<int>(e))];
    auto corner = [&](int t, int i) {
      return tris[t][0] == i || tris[t][1] == i || tris[t][2] == i;
    };
    EXPECT_TRUE(
        std::any_of(m.begin(), m.end(),
                    [&](int t) { return corner(t, edges[e][0]) && corner(t, edges[e][1]); }))
        << "edge " << e;
  }
}

TEST(SurfacePatches, ASheetMovedRigidlyLeavesNothingToTest) {
  const ClothSystem cloth = sheet(24);
  const auto& tris = cloth.surface();
  SurfacePatches patches(tris, edgesOf(tris), static_cast<int>(cloth.inverseMasses().size()));
  const Eigen::Matrix3Xd start = positions(cloth.state());
  // Turned by 60 degrees about a tilted axis and moved: every triangle keeps facing one way.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 3, Vector3d(1, 2, 3).normalized()).matrix();
  const Eigen::Matrix3Xd end = (R * start).colwise() + Vector3d(0.3, -0.2, 0.1);
  EXPECT_EQ(activeAfter(patches, tris, start, end), 0);
  EXPECT_EQ(activeAfter(patches, tris, end, end), 0);
  EXPECT_FALSE(patches.needs(0, 0));
}

TEST(SurfacePatches, ASheetFoldedOntoItselfIsTestedWhereItsLayersMeet) {
  // The sheet in the plane y = 1, folded about the line x = 0 into two layers 0.05 apart: the
  // patches of the two halves that face each other must be tested against each other.
  const ClothSystem cloth = sheet(24);
  const auto& tris = cloth.surface();
  SurfacePatches patches(tris, edgesOf(tris), static_cast<int>(cloth.inverseMasses().size()));
  Eigen::Matrix3Xd x = positions(cloth.state());
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    if (x(0, i) > 0) {  // the right half over the left: x -> -x, 0.05 higher
      x(0, i) = -x(0, i);
      x(1, i) += 0.05;
    }
  EXPECT_GT(activeAfter(patches, tris, x, x), 0);
  const Vector3d far(-0.9, 1.025, x.row(2).mean());  // between the layers, far from the fold
  int below = -1, above = -1;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const Vector3d c = (x.col(tris[t][0]) + x.col(tris[t][1]) + x.col(tris[t][2])) / 3;
    if (std::abs(c.x() - far.x()) + std::abs(c.z() - far.z()) < 0.1)
      (c.y() < far.y() ? below : above) = patches.ofTriangle(static_cast<int>(t));
  }
  ASSERT_GE(below, 0);
  ASSERT_GE(above, 0);
  EXPECT_TRUE(patches.needs(below, above));
  EXPECT_TRUE(patches.active(below) && patches.active(above));
}

TEST(SurfacePatches, ASheetTurnedThroughItselfWithinAStepIsTested) {
  // Each vertex moves straight from x to -x about the sheet's centre (a half turn in its plane):
  // the normal n(t) = (1 - 2t)² n₀ faces the same way at the start and at the end, but its
  // middle Bernstein coefficient is -n₀, and the cone of the step must be wide.
  const ClothSystem cloth = sheet(5);
  const auto& tris = cloth.surface();
  SurfacePatches patches(tris, edgesOf(tris), static_cast<int>(cloth.inverseMasses().size()));
  const Eigen::Matrix3Xd start = positions(cloth.state());
  const Vector3d centre = start.rowwise().mean();
  Eigen::Matrix3Xd end = start;
  for (Eigen::Index i = 0; i < end.cols(); ++i) {
    end(0, i) = 2 * centre.x() - start(0, i);
    end(2, i) = 2 * centre.z() - start(2, i);
  }
  EXPECT_EQ(activeAfter(patches, tris, end, end), 0);  // at either end alone: nothing to test
  EXPECT_EQ(activeAfter(patches, tris, start, start), 0);
  EXPECT_EQ(activeAfter(patches, tris, start, end), patches.count());
}

/// A scene at n = 15 stepped for `seconds` with its selfCollision effect culling or not: the end.
State runWithCulling(const std::string& name, bool cull, double seconds) {
  SceneSpec spec = findScene(name)->spec({});
  SelfCollisionParams p;
  if (const auto* own = spec.find<SelfCollisionParams>()) p = *own;
  spec.remove<SelfCollisionParams>();
  if (name == "cloth") p.thickness = 0.14 * 2.0 / 14;  // the heap's, a seventh of the spacing
  p.cull = cull;
  spec.add(p);
  Scene scene = buildScene(spec);
  Simulation sim(std::move(scene.system), findStepper(scene.solver)->make(), scene.stepSize);
  const auto* sc = static_cast<MechanicalSystem&>(sim.system()).findProjection<SelfCollision>();
  long contacts = 0, culled = 0, steps = 0;
  for (long k = 0; k < std::lround(seconds / scene.stepSize); ++k, ++steps) {
    EXPECT_TRUE(sim.step()) << sim.divergence().value_or("");
    contacts += sc->lastStats().proximity + sc->lastStats().impacts;
    culled += sc->lastStats().patches - sc->lastStats().activePatches;
  }
  if (name != "cloth") {
    EXPECT_GT(contacts, 0) << name;  // the self-collision acted
  }
  if (cull) {
    EXPECT_GT(culled, 0) << name;  // and the culling skipped patches
  }
  return sim.system().state();
}

TEST(SurfacePatches, CullingChangesNoBitOfTheHeapTheDrapeOrTheSwingingCloth) {
  for (const char* name : {"heap", "drape", "cloth"}) {
    const State with = runWithCulling(name, true, 4.0), without = runWithCulling(name, false, 4.0);
    ASSERT_EQ(with.size(), without.size());
    EXPECT_EQ(0, std::memcmp(with.data(), without.data(), sizeof(double) * with.size()))
        << name << ": max difference " << (with - without).cwiseAbs().maxCoeff();
  }
}

}  // namespace
}  // namespace a3
