#include "projections/self_collision.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "a3/mechanical_system.h"
#include "projections/collision_geometry.h"
#include "scene/effect_type.h"

namespace a3 {

// The method (after Bridson, Fedkiw and Anderson 2002, "Robust treatment of collisions,
// contact and friction for cloth animation", simplified):
//
// Every contact is a pair of four particles k with weights w_k, Σ w_k = 0: a vertex and the
// closest point of a triangle, (1, -β_a, -β_b, -β_c) with barycentrics β, or the closest points
// of two edges, (1 - s, s, -(1 - t), -t). Their separation is d = Σ w_k x_k. Moving each
// particle by Δx_k = λ w_k m_k⁻¹ n changes d·n by λ Σ w_k² m_k⁻¹ = λ W, so λ = Δ / W gives the
// change Δ asked for, and the momentum changes by Σ m_k Δx_k = λ n Σ w_k = 0 (pinned particles,
// m⁻¹ = 0, do not move and take no share). The same weights carry velocity impulses.

namespace {

/// The four particles of a pair and their weights.
struct Pair {
  int k[4];
  Eigen::Vector4d w;
};

/// W = Σ w_k² m_k⁻¹: the pair's inverse mass along its normal.
double pairInverseMass(const Pair& p, const Eigen::VectorXd& inv) {
  double W = 0;
  for (int q = 0; q < 4; ++q) W += p.w[q] * p.w[q] * inv[p.k[q]];
  return W;
}

/// Moves the pair's particles so that d·n grows by `delta`: x_k += (Δ / W) w_k m_k⁻¹ n.
void separate(Points x, const Pair& p, const Eigen::Vector3d& n, double delta, double W,
              const Eigen::VectorXd& inv) {
  const double lambda = delta / W;
  for (int q = 0; q < 4; ++q) x.col(p.k[q]) += lambda * p.w[q] * inv[p.k[q]] * n;
}

/// An inelastic impulse along n: if the relative normal velocity u = Σ w_k v_k · n approaches
/// (u < 0), v_k += (-u / W) w_k m_k⁻¹ n makes it 0.
void stopApproach(Points v, const Pair& p, const Eigen::Vector3d& n, double W,
                  const Eigen::VectorXd& inv) {
  double u = 0;
  for (int q = 0; q < 4; ++q) u += p.w[q] * v.col(p.k[q]).dot(n);
  if (u >= 0) return;
  const double j = -u / W;
  for (int q = 0; q < 4; ++q) v.col(p.k[q]) += j * p.w[q] * inv[p.k[q]] * n;
}

bool sharesVertex(const std::array<int, 2>& e, const std::array<int, 2>& f) {
  return e[0] == f[0] || e[0] == f[1] || e[1] == f[0] || e[1] == f[1];
}

bool hasVertex(const Eigen::Vector3i& t, int i) { return t[0] == i || t[1] == i || t[2] == i; }

/// The contact tolerance eps of the continuous tests and of the boxes that look for them, over
/// the thickness.
constexpr double kTolerance = 1e-4;

/// How far an impact's end positions are moved apart along its normal: a tenth of the
/// thickness (the proximity pass of the next step restores the rest).
constexpr double kImpactGap = 0.1;

/// The most candidate pairs a projection takes to its exact tests, over all its passes, per
/// vertex and edge. A cloth whose layers keep the thickness apart has few (at most 1.7 a pass,
/// 2 passes a step, on the folded 64 x 64 heap, its densest case:
/// bench/micro_self_collision.cpp); one that has blown up overlaps every box with every other
/// and would cost all pairs, O(n²), in each of many passes (22 s for three steps of a 51 x 51
/// drape of triangles under RK4 at 1e-3, the fuzzer's find): past this the projection gives up
/// (Stats::overloaded) and the step goes on to the divergence check, which stops it.
constexpr long kCandidatesPerElement = 64;
/// The same for the entries of the hashes looked at: when one box is huge the cells are, and
/// each query scans most entries without finding an overlap (at most 42 a pass on the folded
/// heap).
constexpr long kScansPerElement = 1024;

/// The hashes' cell is the largest box's extent over this (measured: 1.5 beat 1 and 2 on the
/// 64 x 64 heap and cloth); a box then spans at most 3 cells on an axis (SpatialHash::kSpan).
constexpr double kCellsPerExtent = 1.5;
static_assert(kCellsPerExtent <= SpatialHash::kSpan - 1, "a box would span too many cells");

/// The largest displacement over the step of points first .. last relative to the first one's,
/// max_k |Δx_k - Δx_first|.
double spreadOf(const Eigen::Vector3d x0[4], const Eigen::Vector3d x1[4], int first, int last) {
  const Eigen::Vector3d ref = x1[first] - x0[first];
  double m = 0;
  for (int q = first + 1; q <= last; ++q) m = std::max(m, ((x1[q] - x0[q]) - ref).squaredNorm());
  return std::sqrt(m);
}

/// The mesh's edges, each once (i < j), after checking that every corner names one of the
/// system's n particles.
std::vector<std::array<int, 2>> meshEdges(const std::vector<Eigen::Vector3i>& triangles, int n) {
  std::vector<std::array<int, 2>> edges;
  for (const Eigen::Vector3i& t : triangles)
    for (int q = 0; q < 3; ++q) {
      if (t[q] < 0 || t[q] >= n)
        throw std::invalid_argument("selfCollision: a triangle names a particle the system lacks");
      const int a = t[q], b = t[(q + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace

SelfCollision::SelfCollision(const std::vector<Eigen::Vector3i>& triangles,
                             const Eigen::VectorXd& inverseMasses, const SelfCollisionParams& p)
    : p_(p),
      triangles_(triangles),
      edges_(meshEdges(triangles, static_cast<int>(inverseMasses.size()))),
      w_(inverseMasses),
      patches_(triangles_, edges_, static_cast<int>(inverseMasses.size())),
      triangleHash_(static_cast<int>(triangles.size())),
      edgeHash_(static_cast<int>(edges_.size())) {
  if (!(p.thickness > 0) || !std::isfinite(p.thickness))
    throw std::invalid_argument("selfCollision: thickness: found " + std::to_string(p.thickness) +
                                ", expected a finite number > 0");
  if (p.passes < 1) throw std::invalid_argument("selfCollision: passes: expected at least 1");
  const int n = static_cast<int>(inverseMasses.size());
  vertexBoxes_.resize(n);
  edgeBoxes_.resize(edges_.size());
  triangleBoxes_.resize(triangles_.size());
  startNormals_.resize(triangles_.size());
  normalOfProjection_.assign(triangles_.size(), 0);
  frozen_.assign(n, 0);
}

SelfCollision::Stats SelfCollision::lastStats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

double SelfCollision::makeBoxes(ConstPoints a, ConstPoints b, double pad) const {
  const Eigen::Vector3d grow = Eigen::Vector3d::Constant(pad);
  double extent = 0;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    SpatialHash::Box& box = vertexBoxes_[i];
    box.min() = a.col(i).cwiseMin(b.col(i)) - grow;
    box.max() = a.col(i).cwiseMax(b.col(i)) + grow;
  }
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    SpatialHash::Box& box = edgeBoxes_[e];
    box = vertexBoxes_[edges_[e][0]];
    box.extend(vertexBoxes_[edges_[e][1]]);
    extent = std::max(extent, box.sizes().maxCoeff());
  }
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    SpatialHash::Box& box = triangleBoxes_[t];
    box = vertexBoxes_[triangles_[t][0]];
    box.extend(vertexBoxes_[triangles_[t][1]]);
    box.extend(vertexBoxes_[triangles_[t][2]]);
    extent = std::max(extent, box.sizes().maxCoeff());
  }
  // Slightly more than the largest box over kCellsPerExtent, so that none spans more than
  // kSpan cells on an axis.
  return 1.001 * extent / kCellsPerExtent + 1e-12;
}

bool SelfCollision::broadPhase(ConstPoints a, ConstPoints b, bool haveStart, double pad) const {
  const double cell = makeBoxes(a, b, pad);
  if (p_.cull && !cull(a, b)) return false;
  if (haveStart) updateStartNormals(a);
  triangleHash_.build(triangleBoxes_.data(), static_cast<int>(triangleBoxes_.size()), cell);
  edgeHash_.build(edgeBoxes_.data(), static_cast<int>(edgeBoxes_.size()), cell);
  return true;
}

bool SelfCollision::cull(ConstPoints a, ConstPoints b) const {
  // Culling: the elements of patches that can touch nothing leave the broad phase (their boxes
  // emptied), and a candidate pair is tested only if its patches need it.
  patches_.update(a, b, triangleBoxes_);
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    if (!patches_.active(patches_.ofTriangle(static_cast<int>(t)))) triangleBoxes_[t].setEmpty();
  for (std::size_t e = 0; e < edges_.size(); ++e)
    if (!patches_.active(patches_.ofEdge(static_cast<int>(e)))) edgeBoxes_[e].setEmpty();
  if (stats_.passes == 0) {
    stats_.activePatches = patches_.activeCount();
    stats_.patches = patches_.count();
  }
  return patches_.activeCount() != 0;  // else nothing can touch: no broad phase
}

void SelfCollision::updateStartNormals(ConstPoints start) const {
  // The unit normals at the start of the triangles this pass may test, for the filters; each
  // once a projection (the start does not move).
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    if (normalOfProjection_[t] == projection_ ||
        (p_.cull && !patches_.active(patches_.ofTriangle(static_cast<int>(t)))))
      continue;
    normalOfProjection_[t] = projection_;
    const Eigen::Vector3i& tri = triangles_[t];
    const Eigen::Vector3d n =
        (start.col(tri[1]) - start.col(tri[0])).cross(start.col(tri[2]) - start.col(tri[0]));
    const double len = n.norm();
    startNormals_[t] = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
  }
}

// The narrow phase of one pass, over the candidate pairs the hashes give: each pair closer than
// the thickness at the end is pushed apart (proximity, in kProximity), and given a start each
// is tested for an impact over start → x (continuous detection), answered or, in kFreeze, its
// particles frozen (impact zones). The candidates and the entries scanned count against the
// projection's budgets (see kCandidatesPerElement).
class SelfCollision::Pass {
 public:
  Pass(const SelfCollision& s, Points x, Points v, ConstPoints start, Mode mode);
  /// Vertex–triangle: p = x_i, q = Σ β x_abc its closest point.
  void vertexTriangles();
  /// Edge–edge: the closest points p = x_a + s (x_b - x_a), q = x_c + t (x_d - x_c).
  void edgeEdges();
  /// Records the candidates and scans in the stats; returns the impacts found.
  int finish();

 private:
  /// Whether elements of patches p and q are tested against each other.
  bool tested(int p, int q) const { return !s_.p_.cull || s_.patches_.needs(p, q); }
  /// Counts a candidate; whether the projection is past its budget (it gives up).
  bool overloaded() {
    return s_.stats_.overloaded || (s_.stats_.overloaded = ++candidates_ > budget_);
  }
  /// The exact tests of vertex i against triangle t, and of edge e against edge f: proximity,
  /// then continuous detection.
  void vertexTriangle(int i, int t);
  void edgeEdge(int e, int f);
  /// Proximity of a pair: sets endDist to its distance at the end, pushes it when closer than
  /// the thickness; returns whether it was pushed.
  bool vertexTriangleProximity(Pair& pair, double& endDist);
  bool edgeEdgeProximity(Pair& pair, double& endDist);
  /// Continuous detection of a pair (endDist its end distance, negative when not measured).
  void vertexTriangleContinuous(Pair& pair, int t, double endDist);
  void edgeEdgeContinuous(Pair& pair, double endDist);
  Eigen::Vector3d normalOf(const Eigen::Vector3d& d, Eigen::Vector3d fallback,
                           const Pair& pair) const;
  bool push(const Pair& pair, const Eigen::Vector3d& d, double dist, const Eigen::Vector3d& face);
  void answer(const Pair& pair, const Impact& hit);
  void freeze(const Pair& pair);
  /// x0_, x1_: the pair's particles at the start and at the end.
  void load(const Pair& pair);
  bool vertexTriangleApart(int t, double endDist) const;
  bool edgesApart(double endDist) const;

  const SelfCollision& s_;
  Points x_, v_;
  ConstPoints start_;
  const bool haveStart_, proximity_, respond_;
  const double thick_, eps_;
  long budget_, scanBudget_;
  long candidates_, scanned_;  ///< so far in this projection
  int found_ = 0;
  Eigen::Vector3d x0_[4], x1_[4];
};

SelfCollision::Pass::Pass(const SelfCollision& s, Points x, Points v, ConstPoints start, Mode mode)
    : s_(s),
      x_(x),
      v_(v),
      start_(start),
      haveStart_(start.cols() == x.cols()),
      proximity_(mode == Mode::kProximity),
      // Every pass with a start looks for impacts too (after the proximity pass pushed a pair,
      // the rounds after it look again from the pushed state).
      respond_(mode != Mode::kFreeze),
      thick_(s.p_.thickness),
      eps_(kTolerance * s.p_.thickness),
      candidates_(s.stats_.candidates),
      scanned_(s.stats_.scanned) {
  // The candidates the exact tests may take and the entries the queries may scan in a
  // projection (see kCandidatesPerElement): past them the projection gives up.
  const long elements = static_cast<long>(x.cols() + s.edges_.size());
  budget_ = kCandidatesPerElement * elements;
  scanBudget_ = kScansPerElement * elements;
}

void SelfCollision::Pass::vertexTriangles() {
  const SelfCollision& s = s_;
  for (Eigen::Index i = 0; i < x_.cols() && !(s.stats_.overloaded |= scanned_ > scanBudget_); ++i) {
    const int patch = s.patches_.ofVertex(static_cast<int>(i));
    if (s.p_.cull && !s.patches_.active(patch)) continue;
    scanned_ += s.triangleHash_.query(s.vertexBoxes_[i], [&](int t) {
      if (hasVertex(s.triangles_[t], static_cast<int>(i)) ||
          !tested(patch, s.patches_.ofTriangle(t)))
        return;
      if (overloaded()) return;
      vertexTriangle(static_cast<int>(i), t);
    });
  }
}

void SelfCollision::Pass::edgeEdges() {
  const SelfCollision& s = s_;
  for (std::size_t e = 0; e < s.edges_.size() && !(s.stats_.overloaded |= scanned_ > scanBudget_);
       ++e) {
    const int patch = s.patches_.ofEdge(static_cast<int>(e));
    if (s.p_.cull && !s.patches_.active(patch)) continue;
    scanned_ += s.edgeHash_.query(s.edgeBoxes_[e], static_cast<int>(e) + 1, [&](int f) {
      if (sharesVertex(s.edges_[e], s.edges_[f]) || !tested(patch, s.patches_.ofEdge(f))) return;
      if (overloaded()) return;
      edgeEdge(static_cast<int>(e), f);
    });
  }
}

int SelfCollision::Pass::finish() {
  s_.stats_.candidates = candidates_;
  s_.stats_.scanned = scanned_;
  return found_;
}

void SelfCollision::Pass::vertexTriangle(int i, int t) {
  const Eigen::Vector3i& tri = s_.triangles_[t];
  Pair pair{{i, tri[0], tri[1], tri[2]}, Eigen::Vector4d::Zero()};
  double endDist = -1;
  if (proximity_ && vertexTriangleProximity(pair, endDist)) return;
  if (haveStart_) vertexTriangleContinuous(pair, t, endDist);
}

void SelfCollision::Pass::edgeEdge(int e, int f) {
  const int a = s_.edges_[e][0], b = s_.edges_[e][1], c = s_.edges_[f][0], dd = s_.edges_[f][1];
  Pair pair{{a, b, c, dd}, Eigen::Vector4d::Zero()};
  double endDist = -1;
  if (proximity_ && edgeEdgeProximity(pair, endDist)) return;
  if (haveStart_) edgeEdgeContinuous(pair, endDist);
}

// Continuous detection of a vertex–triangle pair over start → x, after the filters: its first
// impact, answered.
void SelfCollision::Pass::vertexTriangleContinuous(Pair& pair, int t, double endDist) {
  load(pair);
  if (vertexTriangleApart(t, endDist)) return;
  if (auto hit = vertexTriangleImpact(x0_, x1_, eps_)) {
    pair.w = hit->w;
    answer(pair, *hit);
  }
}

// The same for an edge–edge pair.
void SelfCollision::Pass::edgeEdgeContinuous(Pair& pair, double endDist) {
  load(pair);
  if (edgesApart(endDist)) return;
  if (auto hit = edgeEdgeImpact(x0_, x1_, eps_)) {
    pair.w = hit->w;
    answer(pair, *hit);
  }
}

// d = x_i - Σ β x_abc, β the barycentrics of the closest point; `face` the triangle's normal.
bool SelfCollision::Pass::vertexTriangleProximity(Pair& pair, double& endDist) {
  const Points& x = x_;
  const int i = pair.k[0], ta = pair.k[1], tb = pair.k[2], tc = pair.k[3];
  const Eigen::Vector3d beta = closestOnTriangle(x.col(i), x.col(ta), x.col(tb), x.col(tc));
  const Eigen::Vector3d d =
      x.col(i) - (beta[0] * x.col(ta) + beta[1] * x.col(tb) + beta[2] * x.col(tc));
  endDist = d.norm();
  if (!(endDist < thick_)) return false;
  pair.w = Eigen::Vector4d(1, -beta[0], -beta[1], -beta[2]);
  const Eigen::Vector3d face = (x.col(tb) - x.col(ta)).cross(x.col(tc) - x.col(ta)).normalized();
  return push(pair, d, endDist, face);
}

// d = Σ w_k x_k with the weights (1 - s, s, -(1 - t), -t) of the closest points; `face` the
// normal of both edges.
bool SelfCollision::Pass::edgeEdgeProximity(Pair& pair, double& endDist) {
  const Points& x = x_;
  const int a = pair.k[0], b = pair.k[1], c = pair.k[2], dd = pair.k[3];
  const Eigen::Vector2d st = closestOnSegments(x.col(a), x.col(b), x.col(c), x.col(dd));
  pair.w = Eigen::Vector4d(1 - st[0], st[0], -(1 - st[1]), -st[1]);
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (int q = 0; q < 4; ++q) d += pair.w[q] * x.col(pair.k[q]);
  endDist = d.norm();
  if (!(endDist < thick_)) return false;
  const Eigen::Vector3d cross = (x.col(b) - x.col(a)).cross(x.col(dd) - x.col(c));
  return push(pair, d, endDist, cross.normalized());
}

// The normal of a pair in contact (d = 0): `fallback`, oriented by the side the pair had at the
// start when that is known.
Eigen::Vector3d SelfCollision::Pass::normalOf(const Eigen::Vector3d& d, Eigen::Vector3d fallback,
                                              const Pair& pair) const {
  const double len = d.norm();
  if (len > 1e-12 * thick_) return Eigen::Vector3d(d / len);
  if (haveStart_) {
    Eigen::Vector3d d0 = Eigen::Vector3d::Zero();
    for (int q = 0; q < 4; ++q) d0 += pair.w[q] * start_.col(pair.k[q]);
    if (d0.dot(fallback) < 0) fallback = -fallback;
  }
  return fallback;
}

// Proximity: a pair closer than the thickness at its separation d = Σ w_k x_k is pushed to the
// thickness along n = d / |d| (`face` when d = 0) and its approach stopped. Returns whether it
// was.
bool SelfCollision::Pass::push(const Pair& pair, const Eigen::Vector3d& d, double dist,
                               const Eigen::Vector3d& face) {
  const double W = pairInverseMass(pair, s_.w_);
  if (!(W > 0)) return false;
  if (dist <= 1e-12 * thick_ && !(face.norm() > 0)) return false;
  const Eigen::Vector3d n = normalOf(d, face, pair);
  separate(x_, pair, n, thick_ - dist, W, s_.w_);
  stopApproach(v_, pair, n, W, s_.w_);
  ++s_.stats_.proximity;
  return true;
}

// An impact: answered (the end separation along n made kImpactGap × thickness, the approach
// stopped) or, in the fallback, its particles frozen at their start.
void SelfCollision::Pass::answer(const Pair& pair, const Impact& hit) {
  ++found_;
  if (!respond_) {
    freeze(pair);
    return;
  }
  const double W = pairInverseMass(pair, s_.w_);
  if (!(W > 0)) return;
  double s1 = 0;  // the end separation along n, (Σ w_k x_k) · n
  for (int q = 0; q < 4; ++q) s1 += pair.w[q] * x_.col(pair.k[q]).dot(hit.n);
  const double gap = kImpactGap * s_.p_.thickness;
  if (s1 < gap) separate(x_, pair, hit.n, gap - s1, W, s_.w_);
  stopApproach(v_, pair, hit.n, W, s_.w_);
  ++s_.stats_.impacts;
}

// Impact zones: the pair's movable particles go back to their start, frozen there.
void SelfCollision::Pass::freeze(const Pair& pair) {
  for (int q = 0; q < 4; ++q) {
    const int k = pair.k[q];
    if (s_.w_[k] == 0 || s_.frozen_[k]) continue;
    x_.col(k) = start_.col(k);
    s_.frozen_[k] = 1;
    ++s_.stats_.frozen;
  }
}

void SelfCollision::Pass::load(const Pair& pair) {
  for (int q = 0; q < 4; ++q) {
    x0_[q] = start_.col(pair.k[q]);
    x1_[q] = x_.col(pair.k[q]);
  }
}

// Conservative filters: seen from the vertex, every point of the triangle moves by at most the
// spread m of its corners' displacements, so dist(p(t), T(t)) >= dist(p(0), T(0)) - m and >=
// dist(p(1), T(1)) - m; a pair farther apart than eps + m at the start or at the end cannot
// meet. The distance to the plane of a triangle is at most that to the triangle: its start
// plane is tried first. `endDist` is the end distance when known (else negative).
bool SelfCollision::Pass::vertexTriangleApart(int t, double endDist) const {
  const Eigen::Vector3d *x0 = x0_, *x1 = x1_;
  const double m = spreadOf(x0, x1, 0, 3);
  if (endDist > eps_ + m) return true;
  const Eigen::Vector3d& n0 = s_.startNormals_[t];
  if (std::abs(n0.dot(x0[0] - x0[1])) > (eps_ + m) * (1 + 1e-12)) return true;
  const Eigen::Vector3d b = closestOnTriangle(x0[0], x0[1], x0[2], x0[3]);
  const double d0 = (x0[0] - (b[0] * x0[1] + b[1] * x0[2] + b[2] * x0[3])).norm();
  return d0 > eps_ + m;
}

// The same for two edges, each moving by at most the spread of its ends relative to one common
// point: dist(t) >= dist(0) - 2 m and >= dist(1) - 2 m. The distance of their lines,
// |r · (u × w)| / |u × w| (u, w their directions, r between their first ends), is at most that
// of the segments: it is tried first.
bool SelfCollision::Pass::edgesApart(double endDist) const {
  const Eigen::Vector3d *x0 = x0_, *x1 = x1_;
  const double m = 2 * spreadOf(x0, x1, 0, 3);
  if (endDist > eps_ + m) return true;
  const Eigen::Vector3d c = (x0[1] - x0[0]).cross(x0[3] - x0[2]);
  const double r = (x0[2] - x0[0]).dot(c), lim = (eps_ + m) * (1 + 1e-12);
  if (r * r > lim * lim * c.squaredNorm()) return true;
  const Eigen::Vector2d st = closestOnSegments(x0[0], x0[1], x0[2], x0[3]);
  const double d0 = ((x0[0] + st[0] * (x0[1] - x0[0])) - (x0[2] + st[1] * (x0[3] - x0[2]))).norm();
  return d0 > eps_ + m;
}

int SelfCollision::pass(Points x, Points v, ConstPoints start, Mode mode) const {
  const bool haveStart = start.cols() == x.cols();
  const bool proximity = mode == Mode::kProximity;
  const ConstPoints end(x.data(), 3, x.cols());
  // The boxes: over the step (start ∪ end) when looking for impacts, grown by half the
  // thickness when looking for proximity (pairs closer than it at the end overlap), else by
  // the contact tolerance.
  const double pad = proximity ? 0.5 * p_.thickness : kTolerance * p_.thickness;
  const bool any = broadPhase(haveStart ? start : end, end, haveStart, pad);
  ++stats_.passes;
  if (!any) return 0;
  Pass narrow(*this, x, v, start, mode);
  narrow.vertexTriangles();
  narrow.edgeEdges();
  return narrow.finish();
}

void SelfCollision::project(Points x, Points v, ConstPoints start, double, double) const {
  std::lock_guard<std::mutex> lock(mutex_);
  stats_ = Stats{};
  if (x.cols() != static_cast<Eigen::Index>(frozen_.size()) || !x.allFinite()) return;
  const bool haveStart = start.cols() == x.cols() && start.allFinite();
  const ConstPoints none(nullptr, 3, 0);
  ++projection_;  // the start normals computed before are stale
  // The first pass pushes the pairs closer than the thickness apart and, over the same
  // candidates, looks for impacts over the step. When it pushed none, nothing moved but the
  // impacts it answered: it was the first round of continuous detection, and a round that
  // finds no impact ends the projection. Else the rounds start afresh from the pushed state.
  const int impacts = pass(x, v, haveStart ? start : none, Mode::kProximity);
  if (!haveStart || stats_.overloaded) return;
  const bool firstRound = stats_.proximity == 0;
  if (firstRound && impacts == 0) return;
  for (int round = firstRound ? 1 : 0; round < p_.passes; ++round)
    if (pass(x, v, start, Mode::kImpact) == 0 || stats_.overloaded) return;
  impactZones(x, v, start);
}

void SelfCollision::impactZones(Points x, Points v, ConstPoints start) const {
  // The fallback: freeze the particles of every pair that still crosses and look again (a
  // frozen particle does not move over the step, so each round that finds a crossing freezes
  // at least one more particle, or finds only pairs it cannot change, and stops).
  std::fill(frozen_.begin(), frozen_.end(), 0);
  int before = -1;
  while (stats_.frozen != before) {
    before = stats_.frozen;
    if (pass(x, v, start, Mode::kFreeze) == 0 || stats_.overloaded) break;
  }
  if (stats_.frozen == 0) return;
  // The frozen particles move on together with their mean velocity v̄ = Σ m v / Σ m (m = 1 / m⁻¹),
  // which keeps their momentum.
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  double mass = 0;
  for (Eigen::Index k = 0; k < x.cols(); ++k)
    if (frozen_[k]) {
      momentum += v.col(k) / w_[k];
      mass += 1 / w_[k];
    }
  const Eigen::Vector3d mean = momentum / mass;
  for (Eigen::Index k = 0; k < x.cols(); ++k)
    if (frozen_[k]) v.col(k) = mean;
}

double SelfCollision::violation(ConstPoints x) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (x.cols() != static_cast<Eigen::Index>(frozen_.size()) || !x.allFinite()) return 0.0;
  const double cell = makeBoxes(x, x, 0.5 * p_.thickness);
  triangleHash_.build(triangleBoxes_.data(), static_cast<int>(triangleBoxes_.size()), cell);
  double worst = 0;
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    triangleHash_.query(vertexBoxes_[i], [&](int t) {
      const Eigen::Vector3i& tri = triangles_[t];
      if (hasVertex(tri, static_cast<int>(i))) return;
      const Eigen::Vector3d beta =
          closestOnTriangle(x.col(i), x.col(tri[0]), x.col(tri[1]), x.col(tri[2]));
      const double dist =
          (x.col(i) - (beta[0] * x.col(tri[0]) + beta[1] * x.col(tri[1]) + beta[2] * x.col(tri[2])))
              .norm();
      worst = std::max(worst, p_.thickness - dist);
    });
  return worst;
}

void SelfCollision::describeContacts(ConstPoints x, std::vector<Contact>& out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (x.cols() != static_cast<Eigen::Index>(frozen_.size()) || !x.allFinite()) return;
  // The projection pushes pairs apart to the thickness exactly: a relative slack for round-off.
  const double reach = p_.thickness * (1 + 1e-6);
  const double cell = makeBoxes(x, x, 0.5 * reach);
  triangleHash_.build(triangleBoxes_.data(), static_cast<int>(triangleBoxes_.size()), cell);
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    // The nearest triangle within reach of vertex i, if any.
    double nearest = reach;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    triangleHash_.query(vertexBoxes_[i], [&](int t) {
      const Eigen::Vector3i& tri = triangles_[t];
      if (hasVertex(tri, static_cast<int>(i))) return;
      const Eigen::Vector3d beta =
          closestOnTriangle(x.col(i), x.col(tri[0]), x.col(tri[1]), x.col(tri[2]));
      const Eigen::Vector3d d =
          x.col(i) - (beta[0] * x.col(tri[0]) + beta[1] * x.col(tri[1]) + beta[2] * x.col(tri[2]));
      const double dist = d.norm();
      if (dist > nearest || !(dist > 0)) return;
      nearest = dist;
      normal = d / dist;
    });
    if (normal.squaredNorm() > 0) out.push_back({x.col(i), normal});
  }
}

namespace {

/// The least distance, at positions x, of a vertex from a triangle it is not a corner of
/// (infinity when there is no such pair). First an upper bound U from the first triangle
/// alone, O(n); then the pairs closer than U, through the hash with boxes grown by U / 2, so
/// that the search stays local: U − violation at thickness U.
double leastApproach(const std::vector<Eigen::Vector3i>& triangles, const Eigen::VectorXd& w,
                     ConstPoints x) {
  const Eigen::Vector3i& t0 = triangles.front();
  double bound = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    if (hasVertex(t0, static_cast<int>(i))) continue;
    const Eigen::Vector3d b = closestOnTriangle(x.col(i), x.col(t0[0]), x.col(t0[1]), x.col(t0[2]));
    bound = std::min(
        bound,
        (x.col(i) - (b[0] * x.col(t0[0]) + b[1] * x.col(t0[1]) + b[2] * x.col(t0[2]))).norm());
  }
  if (!(bound > 0) || !std::isfinite(bound)) return bound;
  SelfCollisionParams probe;
  probe.thickness = bound;
  return bound - SelfCollision(triangles, w, probe).violation(x);
}

}  // namespace

const EffectType& selfCollisionEffectType() {
  static const EffectType type{
      "selfCollision",
      typeid(SelfCollisionParams),
      [] { return std::any(SelfCollisionParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& p = paramsOf<SelfCollisionParams>(a);
        f.positive("thickness", p.thickness);
        f.integer("passes", p.passes, 1, 100);
      },
      [](MechanicalSystem& s, const std::any& a) {
        if (s.surface().empty())
          throw std::invalid_argument("selfCollision needs a system with a surface (a cloth)");
        const auto& p = paramsOf<SelfCollisionParams>(a);
        // A layer as thick as the gap between a vertex and a triangle of the starting cloth
        // would push the cloth apart in its own plane (and make every pair a contact).
        const double least = leastApproach(s.surface(), s.inverseMasses(), positions(s.state()));
        if (!(least > 0))
          throw std::invalid_argument(
              "selfCollision: no thickness fits the starting cloth: a vertex lies on a triangle "
              "it is not a corner of (a cloth of zero width, or its particles too close to tell "
              "apart); expected a cloth whose vertices are apart");
        if (!(p.thickness < least)) {
          char buf[320];
          std::snprintf(buf, sizeof buf,
                        "selfCollision: thickness: found %g, expected less than %g, the least "
                        "distance between a vertex and a triangle it is not a corner of in the "
                        "starting cloth",
                        p.thickness, least);
          throw std::invalid_argument(buf);
        }
        s.addProjection(std::make_unique<SelfCollision>(s.surface(), s.inverseMasses(), p));
      },
  };
  return type;
}

}  // namespace a3
