#pragma once
// Patches of a triangle mesh and their normal cones: what lets self-collision skip the parts of
// a cloth that cannot touch themselves.
//
// A connected piece of surface whose normals all lie strictly within a cone of half-angle below
// 90 degrees, and whose contour does not overlap itself seen along the cone's axis, cannot
// intersect itself (Volino and Magnenat-Thalmann 1994; Provot 1997): seen along the axis every
// triangle faces the same way, so the piece is a height field over its shadow. Over a step with
// linear motion a triangle's normal n(t) = e1(t) × e2(t) is quadratic in t,
//   n(t) = (1 - t)² n₀ + 2 t (1 - t) n½ + t² n₁,  n½ = (e1⁰ × e2¹ + e1¹ × e2⁰) / 2,
// a combination with non-negative weights of n₀, n½ and n₁: a cone that holds these three holds
// n(t) for the whole step (Tang et al. 2009's continuous normal cones).
//
// The patches are grown once, at construction, from the mesh's connectivity alone: compact
// pieces of about √T of its T triangles each, then merged two by two with a neighbour into a
// hierarchy whose nodes are connected pieces of surface. Each update measures every node's box
// and cone and walks the hierarchy from its root, as a bounding-volume hierarchy is walked, to
// decide which pairs of patches need their elements tested against each other:
//  - a node against itself, unless it is connected and its cone is narrow;
//  - two nodes whose boxes overlap, unless they share a vertex and the cone of the two
//    together is narrow (the pair is then one connected piece of surface).
// The contour test is left out: a patch is a block of neighbouring triangles, and its shadow
// could only fold over itself through a shear of its triangles that no cloth survives. The
// self-collision tests check the outcome with an exact test of every pair of triangles.

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "a3/state.h"

namespace a3 {

class SurfacePatches {
 public:
  using Box = Eigen::AlignedBox3d;

  /// The patches of `triangles` over `vertices` particles; `edges` are the mesh's edges (each
  /// takes the patch of a triangle it borders). A vertex of no triangle has no patch (-1): it is
  /// tested against everything, and every patch then stays active.
  SurfacePatches(const std::vector<Eigen::Vector3i>& triangles,
                 const std::vector<std::array<int, 2>>& edges, int vertices);

  /// Cones and boxes over the motion from positions a to b (a and b may be the same), the boxes
  /// from the triangles' boxes (which must hold their corners over the motion and any padding);
  /// then which pairs of patches need testing. No allocation.
  void update(ConstPoints a, ConstPoints b, const std::vector<Box>& triangleBoxes);

  /// Whether elements of patches p and q (either -1: always) must be tested against each other.
  bool needs(int p, int q) const {
    return p < 0 || q < 0 || need_[static_cast<std::size_t>(p) * count_ + q] != 0;
  }
  /// Whether any element of patch p (-1: always) must be tested against anything.
  bool active(int p) const { return p < 0 || active_[p] != 0; }

  int ofVertex(int i) const { return vertexPatch_[i]; }
  int ofEdge(int e) const { return edgePatch_[e]; }
  int ofTriangle(int t) const { return trianglePatch_[t]; }
  int count() const { return count_; }
  /// The patches the last update left active.
  int activeCount() const { return activeCount_; }

 private:
  /// A cone of directions: a unit axis and a half-angle in radians (π: no cone, the axis zero).
  struct Cone {
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    double halfAngle = M_PI;
  };
  /// A node of the hierarchy: a patch (the first count_ nodes) or the union of two nodes.
  struct Node {
    int child[2] = {-1, -1};  ///< -1 for a patch
    bool connected = true;    ///< its triangles form one piece (joined through shared vertices)
    Box box;
    Cone cone;
  };
  /// A cone that holds cones a and b.
  static Cone join(const Cone& a, const Cone& b);
  /// Whether a patch of node a is adjacent to (shares a vertex with) a patch of node b.
  bool adjacent(int a, int b) const;
  /// Marks the pairs of patches under node k that need testing; the same for those between the
  /// patches under nodes a and b.
  void markSelf(int k);
  void markPair(int a, int b);

  // The construction's stages, in order.
  /// trianglePatch_ and count_: patches grown breadth-first over the triangles' `neighbours`.
  void growPatches(const std::vector<std::vector<int>>& neighbours);
  /// firstTriangle_ and patchTriangles_: each patch's triangles, in order.
  void listPatchTriangles();
  /// vertexPatch_, and members_ and reach_ of the patches.
  void markAdjacency(int vertices);
  /// nodes_ above the patches and root_.
  void buildHierarchy();
  /// The nodes of the hierarchy's next level above `level`; `size` the patches under each node.
  std::vector<int> nextLevel(const std::vector<int>& level, std::vector<int>& size);
  /// A new node, the union of nodes a and b (connected if both are and `connected`); its index.
  int joinNodes(int a, int b, bool connected, std::vector<int>& size);
  /// edgePatch_: the patch of a triangle each edge is a side of, from the sorted `sides`
  /// (lower vertex, higher vertex, triangle).
  void assignEdges(const std::vector<std::array<int, 2>>& edges,
                   const std::vector<std::array<int, 3>>& sides);
  /// The words of node's set in `set` (members_ or reach_).
  std::uint64_t* bits(std::vector<std::uint64_t>& set, int node) const {
    return &set[node * words_];
  }

  int count_ = 0;  ///< patches
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<int> trianglePatch_, vertexPatch_, edgePatch_;
  std::vector<int> firstTriangle_;  ///< patch p holds patchTriangles_[first_[p] .. first_[p + 1])
  std::vector<int> patchTriangles_;
  std::vector<Node> nodes_;  ///< children before their parents
  int root_ = -1;            ///< the node that holds every patch (-1: no triangles)
  int words_ = 0;            ///< 64-bit words of a set of patches
  std::vector<std::uint64_t> members_, reach_;  ///< per node: its patches, and those adjacent
  std::vector<char> need_;                      ///< count_ x count_, symmetric
  std::vector<char> active_;
  int activeCount_ = 0;
  bool loose_ = false;  ///< some vertex is a corner of no triangle
};

}  // namespace a3
