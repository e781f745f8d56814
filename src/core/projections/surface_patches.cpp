#include "projections/surface_patches.h"

#include <algorithm>
#include <cmath>

namespace a3 {

namespace {

/// The widest half-angle a cone may have for its patch to be skipped: the theorem's bound, a
/// right angle, less a margin for the rounding of the normals and of the cones' union.
constexpr double kNarrow = 0.45 * M_PI;

double clampedAcos(double c) { return std::acos(std::clamp(c, -1.0, 1.0)); }

/// A side of a triangle: (lower vertex, higher vertex, triangle).
using Side = std::array<int, 3>;

/// Each triangle's sides, sorted: the triangles that share a side are neighbours.
std::vector<Side> sortedSides(const std::vector<Eigen::Vector3i>& triangles) {
  const int T = static_cast<int>(triangles.size());
  std::vector<Side> sides;
  sides.reserve(3 * triangles.size());
  for (int t = 0; t < T; ++t)
    for (int q = 0; q < 3; ++q) {
      const int a = triangles[t][q], b = triangles[t][(q + 1) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), t});
    }
  std::sort(sides.begin(), sides.end());
  return sides;
}

/// The neighbours of each of the T triangles: those it shares a side with (each run of equal
/// sides).
std::vector<std::vector<int>> neighboursOf(const std::vector<Side>& sides, int T) {
  std::vector<std::vector<int>> neighbours(T);
  for (std::size_t s = 0; s < sides.size();) {
    std::size_t end = s;
    while (end < sides.size() && sides[end][0] == sides[s][0] && sides[end][1] == sides[s][1])
      ++end;
    for (std::size_t i = s; i < end; ++i)
      for (std::size_t j = s; j < end; ++j)
        if (i != j) neighbours[sides[i][2]].push_back(sides[j][2]);
    s = end;
  }
  return neighbours;
}

}  // namespace

SurfacePatches::SurfacePatches(const std::vector<Eigen::Vector3i>& triangles,
                               const std::vector<std::array<int, 2>>& edges, int vertices)
    : triangles_(triangles),
      trianglePatch_(triangles.size(), -1),
      vertexPatch_(vertices, -1),
      edgePatch_(edges.size(), -1) {
  const std::vector<Side> sides = sortedSides(triangles);
  growPatches(neighboursOf(sides, static_cast<int>(triangles.size())));
  listPatchTriangles();
  markAdjacency(vertices);
  buildHierarchy();
  loose_ = std::find(vertexPatch_.begin(), vertexPatch_.end(), -1) != vertexPatch_.end();
  assignEdges(edges, sides);
  need_.assign(static_cast<std::size_t>(count_) * count_, 1);
  active_.assign(count_, 1);
  activeCount_ = count_;
}

void SurfacePatches::growPatches(const std::vector<std::vector<int>>& neighbours) {
  const int T = static_cast<int>(neighbours.size());
  // Patches grown breadth-first from the first triangle not yet taken, up to about √T
  // triangles each: compact pieces, about √T of them.
  const int patchSize =
      std::max(8, static_cast<int>(std::lround(std::sqrt(static_cast<double>(T)))));
  std::vector<char> queued(T, 0);
  std::vector<int> queue;
  for (int seed = 0; seed < T; ++seed) {
    if (trianglePatch_[seed] >= 0) continue;
    const int p = count_++;
    queue.assign(1, seed);
    queued[seed] = 1;
    std::size_t head = 0;
    for (int taken = 0; head < queue.size() && taken < patchSize; ++taken) {
      const int t = queue[head++];
      trianglePatch_[t] = p;
      for (int u : neighbours[t])
        if (!queued[u]) {
          queued[u] = 1;
          queue.push_back(u);
        }
    }
    for (std::size_t i = head; i < queue.size(); ++i) queued[queue[i]] = 0;  // left for later
  }
}

void SurfacePatches::listPatchTriangles() {
  const int T = static_cast<int>(triangles_.size());
  firstTriangle_.assign(count_ + 1, 0);
  for (int t = 0; t < T; ++t) ++firstTriangle_[trianglePatch_[t] + 1];
  for (int p = 0; p < count_; ++p) firstTriangle_[p + 1] += firstTriangle_[p];
  patchTriangles_.resize(T);
  std::vector<int> fill(firstTriangle_.begin(), firstTriangle_.end() - 1);
  for (int t = 0; t < T; ++t) patchTriangles_[fill[trianglePatch_[t]]++] = t;
}

void SurfacePatches::markAdjacency(int vertices) {
  const int T = static_cast<int>(triangles_.size());
  // A vertex belongs to the patch of the first triangle it is a corner of, an edge to that of a
  // triangle it is a side of; two patches are adjacent when a vertex is a corner in both.
  words_ = (count_ + 63) / 64;
  members_.assign(static_cast<std::size_t>(count_) * words_, 0);
  reach_.assign(static_cast<std::size_t>(count_) * words_, 0);
  std::vector<std::vector<int>> around(vertices);
  for (int t = 0; t < T; ++t)
    for (int q = 0; q < 3; ++q) {
      const int i = triangles_[t][q];
      if (vertexPatch_[i] < 0) vertexPatch_[i] = trianglePatch_[t];
      around[i].push_back(trianglePatch_[t]);
    }
  for (const std::vector<int>& ps : around)
    for (int p : ps)
      for (int q : ps) bits(reach_, p)[q / 64] |= std::uint64_t{1} << (q % 64);
  for (int p = 0; p < count_; ++p) bits(members_, p)[p / 64] |= std::uint64_t{1} << (p % 64);
}

void SurfacePatches::buildHierarchy() {
  // The hierarchy: at each level every node is joined to the smallest free neighbour it has;
  // a level where no two are neighbours (separate pieces) joins them in order, unconnected.
  nodes_.resize(count_);
  std::vector<int> size(count_, 1), level(count_);  // patches under each node
  for (int p = 0; p < count_; ++p) level[p] = p;
  while (level.size() > 1) level = nextLevel(level, size);
  root_ = level.empty() ? -1 : level[0];
}

std::vector<int> SurfacePatches::nextLevel(const std::vector<int>& level, std::vector<int>& size) {
  std::vector<int> next;
  std::vector<char> taken(level.size(), 0);
  for (std::size_t i = 0; i < level.size(); ++i) {
    if (taken[i]) continue;
    taken[i] = 1;
    std::size_t best = level.size();
    for (std::size_t j = i + 1; j < level.size(); ++j)
      if (!taken[j] && adjacent(level[i], level[j]) &&
          (best == level.size() || size[level[j]] < size[level[best]]))
        best = j;
    if (best == level.size()) {
      next.push_back(level[i]);
      continue;
    }
    taken[best] = 1;
    next.push_back(joinNodes(level[i], level[best], true, size));
  }
  if (next.size() == level.size()) {  // no neighbours left: separate pieces
    next.clear();
    for (std::size_t i = 0; i < level.size(); i += 2)
      next.push_back(i + 1 < level.size() ? joinNodes(level[i], level[i + 1], false, size)
                                          : level[i]);
  }
  return next;
}

int SurfacePatches::joinNodes(int a, int b, bool connected, std::vector<int>& size) {
  const int k = static_cast<int>(nodes_.size());
  Node n;
  n.child[0] = a;
  n.child[1] = b;
  n.connected = connected && nodes_[a].connected && nodes_[b].connected;
  nodes_.push_back(n);
  size.push_back(size[a] + size[b]);
  members_.resize(members_.size() + words_);
  reach_.resize(reach_.size() + words_);
  for (int w = 0; w < words_; ++w) {
    bits(members_, k)[w] = bits(members_, a)[w] | bits(members_, b)[w];
    bits(reach_, k)[w] = bits(reach_, a)[w] | bits(reach_, b)[w];
  }
  return k;
}

void SurfacePatches::assignEdges(const std::vector<std::array<int, 2>>& edges,
                                 const std::vector<std::array<int, 3>>& sides) {
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const std::array<int, 3> key{std::min(edges[e][0], edges[e][1]),
                                 std::max(edges[e][0], edges[e][1]), -1};
    const auto it = std::lower_bound(sides.begin(), sides.end(), key);
    if (it != sides.end() && (*it)[0] == key[0] && (*it)[1] == key[1])
      edgePatch_[e] = trianglePatch_[(*it)[2]];
  }
}

bool SurfacePatches::adjacent(int a, int b) const {
  const std::uint64_t* ra = &reach_[static_cast<std::size_t>(a) * words_];
  const std::uint64_t* mb = &members_[static_cast<std::size_t>(b) * words_];
  for (int w = 0; w < words_; ++w)
    if (ra[w] & mb[w]) return true;
  return false;
}

SurfacePatches::Cone SurfacePatches::join(const Cone& a, const Cone& b) {
  // Axes θ apart: the wider cone if it holds the other (θ + α_b <= α_a), else the cone of
  // half-angle (θ + α_a + α_b) / 2 whose axis is a's turned toward b's by that less α_a.
  Cone c;
  if (!(a.halfAngle < M_PI && b.halfAngle < M_PI)) return c;
  const double theta = clampedAcos(a.axis.dot(b.axis));
  if (theta + b.halfAngle <= a.halfAngle) return a;
  if (theta + a.halfAngle <= b.halfAngle) return b;
  const double half = 0.5 * (theta + a.halfAngle + b.halfAngle);
  if (!(half < M_PI)) return c;
  const double sinTheta = std::sin(theta);
  if (!(sinTheta > 1e-9)) {  // axes (nearly) together: a's axis, widened by θ
    c.axis = a.axis;
    c.halfAngle = std::max(a.halfAngle, b.halfAngle) + theta;
    return c;
  }
  const double turn = half - a.halfAngle;  // between 0 and θ
  c.axis = ((std::sin(theta - turn) * a.axis + std::sin(turn) * b.axis) / sinTheta).normalized();
  c.halfAngle = half;
  return c;
}

void SurfacePatches::update(ConstPoints a, ConstPoints b, const std::vector<Box>& triangleBoxes) {
  // n₀, n½ and n₁ of triangle t (see the header).
  auto normals = [&](int t, Eigen::Vector3d n[3]) {
    const Eigen::Vector3i& tri = triangles_[t];
    const Eigen::Vector3d e1a = a.col(tri[1]) - a.col(tri[0]), e2a = a.col(tri[2]) - a.col(tri[0]);
    const Eigen::Vector3d e1b = b.col(tri[1]) - b.col(tri[0]), e2b = b.col(tri[2]) - b.col(tri[0]);
    n[0] = e1a.cross(e2a);
    n[1] = 0.5 * (e1a.cross(e2b) + e1b.cross(e2a));
    n[2] = e1b.cross(e2b);
  };
  // Each patch's box, and its cone: the axis the mean of its unit normals, the half-angle the
  // widest angle from it.
  Eigen::Vector3d n[3];
  for (int p = 0; p < count_; ++p) {
    Node& node = nodes_[p];
    node.box.setEmpty();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int k = firstTriangle_[p]; k < firstTriangle_[p + 1]; ++k) {
      const int t = patchTriangles_[k];
      node.box.extend(triangleBoxes[t]);
      normals(t, n);
      for (const Eigen::Vector3d& m : n) {
        const double len = m.norm();
        if (len > 0) sum += m / len;
      }
    }
    node.cone = Cone{};
    const double len = sum.norm();
    if (!(len > 0) || !std::isfinite(len)) continue;
    const Eigen::Vector3d axis = sum / len;
    double least = 1;  // the least cosine of a normal's angle from the axis
    for (int k = firstTriangle_[p]; k < firstTriangle_[p + 1]; ++k) {
      normals(patchTriangles_[k], n);
      for (const Eigen::Vector3d& m : n) {
        const double l = m.norm();
        if (l > 0) least = std::min(least, m.dot(axis) / l);
      }
    }
    node.cone = Cone{axis, clampedAcos(least)};
  }
  for (std::size_t k = count_; k < nodes_.size(); ++k) {
    Node& node = nodes_[k];
    const Node &c0 = nodes_[node.child[0]], &c1 = nodes_[node.child[1]];
    node.box = c0.box;
    node.box.extend(c1.box);
    node.cone = join(c0.cone, c1.cone);
  }
  std::fill(need_.begin(), need_.end(), 0);
  std::fill(active_.begin(), active_.end(), 0);
  if (root_ >= 0) markSelf(root_);
  // A vertex of no patch is tested against every triangle: every patch stays in the broad phase.
  if (loose_) std::fill(active_.begin(), active_.end(), 1);
  activeCount_ = static_cast<int>(std::count(active_.begin(), active_.end(), 1));
}

void SurfacePatches::markSelf(int k) {
  const Node& node = nodes_[k];
  if (node.connected && node.cone.halfAngle < kNarrow) return;
  if (k < count_) {
    need_[static_cast<std::size_t>(k) * count_ + k] = 1;
    active_[k] = 1;
    return;
  }
  markSelf(node.child[0]);
  markSelf(node.child[1]);
  markPair(node.child[0], node.child[1]);
}

void SurfacePatches::markPair(int a, int b) {
  const Node &A = nodes_[a], &B = nodes_[b];
  if (!A.box.intersects(B.box)) return;
  if (A.connected && B.connected && join(A.cone, B.cone).halfAngle < kNarrow && adjacent(a, b))
    return;
  if (a < count_ && b < count_) {
    need_[static_cast<std::size_t>(a) * count_ + b] = 1;
    need_[static_cast<std::size_t>(b) * count_ + a] = 1;
    active_[a] = active_[b] = 1;
    return;
  }
  // Down the node that holds more (the later one; a patch has no children).
  if (a > b) {
    markPair(A.child[0], b);
    markPair(A.child[1], b);
  } else {
    markPair(a, B.child[0]);
    markPair(a, B.child[1]);
  }
}

}  // namespace a3
