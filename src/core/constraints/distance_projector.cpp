#include "constraints/distance_projector.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

#include "parallel/parallel_for.h"
#include "parallel/thread_scratch.h"

namespace a3 {

namespace {

// One forest while rows are placed: each particle's rows in it, and its components over the
// particles and one node more, the ground, that stands for every pinned particle (a row joining
// two nodes of one component would close a cycle: J W Jᵀ of a path from the ground back to it,
// a straight line between two pins, is singular).
struct Forest {
  explicit Forest(int n) : degree(n, 0), parent(n + 1) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int root(int p) {
    while (parent[p] != p) p = parent[p] = parent[parent[p]];
    return p;
  }
  std::vector<char> degree;
  std::vector<int> parent;
};

// The forest each row goes to: the first where its movable ends have fewer than two rows and
// are not yet connected (a pinned end is the ground).
std::vector<int> placeRows(const std::vector<DistanceRow>& rows, const Eigen::VectorXd& w) {
  const int n = static_cast<int>(w.size());
  std::vector<Forest> forests;
  std::vector<int> forestOf(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const DistanceRow& r = rows[k];
    const bool mi = w[r.i] > 0, mj = w[r.j] > 0;
    const int u = mi ? r.i : n, v = mj ? r.j : n;
    std::size_t f = 0;
    for (;; ++f) {
      if (f == forests.size()) forests.emplace_back(n);
      Forest& F = forests[f];
      if ((mi && F.degree[r.i] >= 2) || (mj && F.degree[r.j] >= 2)) continue;
      if (F.root(u) == F.root(v)) continue;
      break;
    }
    Forest& F = forests[f];
    if (mi) ++F.degree[r.i];
    if (mj) ++F.degree[r.j];
    F.parent[F.root(u)] = F.root(v);
    forestOf[k] = static_cast<int>(f);
  }
  return forestOf;
}

}  // namespace

void DistanceProjector::build(const std::vector<DistanceRow>& rows,
                              const Eigen::VectorXd& inverseMasses) {
  const Eigen::VectorXd& w = inverseMasses;
  std::vector<DistanceRow> kept;
  for (const DistanceRow& r : rows)
    if (r.i != r.j && w[r.i] + w[r.j] > 0.0) kept.push_back(r);
  const std::vector<int> forestOf = placeRows(kept, w);
  const int forests = kept.empty() ? 0 : *std::max_element(forestOf.begin(), forestOf.end()) + 1;

  std::vector<DistanceRow> ordered;
  ordered.reserve(kept.size());
  pathStart_.assign(1, 0);
  forestStart_.assign(1, 0);
  std::vector<int> incident(2 * w.size(), -1);  // a movable particle's (at most) two rows
  std::vector<char> done(kept.size(), 0);
  for (int f = 0; f < forests; ++f) {
    std::vector<int> mine;
    for (std::size_t k = 0; k < kept.size(); ++k)
      if (forestOf[k] == f) mine.push_back(static_cast<int>(k));
    for (int k : mine)
      for (int p : {kept[k].i, kept[k].j})
        if (w[p] > 0) incident[2 * p + (incident[2 * p] < 0 ? 0 : 1)] = k;
    auto other = [&](int p, int k) {  // p's row other than k, or -1 (p pinned: none)
      if (w[p] == 0) return -1;
      return incident[2 * p] == k ? incident[2 * p + 1] : incident[2 * p];
    };
    // Every component is a path: walk each from one of its ends.
    for (int k : mine) {
      if (done[k]) continue;
      int from = -1;
      for (int p : {kept[k].i, kept[k].j})
        if (from < 0 && other(p, k) < 0) from = p;
      if (from < 0) continue;  // an inner row: reached from an end of its path
      for (int cur = k; cur >= 0 && !done[cur];) {
        DistanceRow r = kept[cur];
        if (r.i != from) std::swap(r.i, r.j);
        ordered.push_back(r);
        done[cur] = 1;
        from = r.j;
        cur = other(from, cur);
      }
      pathStart_.push_back(static_cast<int>(ordered.size()));
    }
    for (int k : mine)
      for (int p : {kept[k].i, kept[k].j}) incident[2 * p] = incident[2 * p + 1] = -1;
    forestStart_.push_back(paths());
  }

  std::map<std::tuple<double, double, bool>, int> materialOf;
  materials_.clear();
  rows_.resize(ordered.size());
  for (std::size_t k = 0; k < ordered.size(); ++k) {
    const DistanceRow& r = ordered[k];
    const auto key = std::make_tuple(r.compliance, r.damping, r.unilateral);
    auto found = materialOf.find(key);
    if (found == materialOf.end()) {
      found = materialOf.emplace(key, static_cast<int>(materials_.size())).first;
      materials_.push_back({r.compliance, r.damping, r.unilateral, 0.0, 0.0});
    }
    rows_[k] = {r.i, r.j, found->second, r.rest};
  }
  lambda_.assign(rows_.size(), 0.0);
  w_ = w;
  longestPath_ = 0;
  for (int p = 0; p < paths(); ++p)
    longestPath_ = std::max(longestPath_, pathStart_[p + 1] - pathStart_[p]);
}

DistanceRow DistanceProjector::row(int k) const {
  const Row& r = rows_[k];
  const Material& m = materials_[r.material];
  return {r.i, r.j, r.rest, m.compliance, m.damping, m.unilateral};
}

void DistanceProjector::begin(double h, Points x, double share) {
  // λ_k ← share (h / h_last)² λ_k on the rigid rows, 0 on the others; x += W Jᵀ λ.
  const double carry = share * h * h * invH2_;  // 0 before the first substep
  const double invH = 1.0 / h;
  invH2_ = invH * invH;
  for (Material& m : materials_) {
    m.alphaTilde = m.compliance * invH2_;       // α̃ = α / h²
    m.gamma = m.compliance * m.damping * invH;  // γ = α c / h
  }
  for (std::size_t k = 0; k < lambda_.size(); ++k) {
    double& l = lambda_[k];
    if (l == 0.0) continue;
    const Row& r = rows_[k];
    l = materials_[r.material].compliance == 0.0 ? carry * l : 0.0;
    if (l == 0.0) continue;
    const Eigen::Vector3d d = x.col(r.i) - x.col(r.j);
    const double len = d.norm();
    if (len == 0.0) {
      l = 0.0;
      continue;
    }
    x.col(r.i) += (w_[r.i] * l / len) * d;
    x.col(r.j) -= (w_[r.j] * l / len) * d;
  }
}

void DistanceProjector::sweep(Points x, ConstPoints x0) {
  for (int f = 0; f < forests(); ++f) {
    const int first = forestStart_[f];
    const int count = forestStart_[f + 1] - first;
    const int rowsIn = pathStart_[forestStart_[f + 1]] - pathStart_[first];
    const int least = std::max(
        1, static_cast<int>(static_cast<long>(kMinRowsPerBlock) * count / std::max(1, rowsIn)));
    parallelFor(count, grainFor(count, least),
                [&](int begin, int end) { solvePaths(x, x0, first + begin, first + end); });
  }
}

void DistanceProjector::solvePaths(Points x, ConstPoints x0, int begin, int end) {
  PathRow* scratch =
      threadScratch<DistanceProjector, 1, PathRow>(std::size_t{kLanes} * longestPath_)[0];
  for (int p = begin; p < end; p += kLanes) {
    const int lanes = std::min(kLanes, end - p);
    for (int l = 0; l < lanes; ++l)
      prepare(ConstPoints(x.data(), 3, x.cols()), x0, pathStart_[p + l], pathStart_[p + l + 1],
              scratch + l * longestPath_);
    eliminate(x, p, lanes, scratch);
  }
}

void DistanceProjector::prepare(ConstPoints x, ConstPoints x0, int first, int last,
                                PathRow* s) const {
  // The rows at x: n_k, the right-hand side -C - α̃ λ - γ n·(Δx_i - Δx_j), and the diagonal
  // (1 + γ)(w_i + w_j) + α̃ (kept in super until the elimination needs it); an inactive row
  // (a slack unilateral one, or one of zero length) is Δλ = 0: n = 0, diagonal 1.
  for (int k = first; k < last; ++k) {
    const Row& r = rows_[k];
    const Material& m = materials_[r.material];
    const double l = lambda_[k];
    PathRow& o = s[k - first];
    const Eigen::Vector3d d = x.col(r.i) - x.col(r.j);
    const double len = d.norm();
    const double c = len - r.rest;
    if (len == 0.0 || (m.unilateral && c <= 0.0 && l == 0.0)) {
      o.n.setZero();
      o.rhs = 0.0;
      o.super = 1.0;
      o.gamma = 0.0;
      continue;
    }
    const Eigen::Vector3d n = d / len;
    o.n = n;
    const double g = m.gamma;
    o.gamma = g;
    double rate = 0.0;
    if (g != 0.0) rate = n.dot((x.col(r.i) - x0.col(r.i)) - (x.col(r.j) - x0.col(r.j)));
    o.rhs = -c - m.alphaTilde * l - g * rate;
    o.super = (1.0 + g) * (w_[r.i] + w_[r.j]) + m.alphaTilde;
  }
}

void DistanceProjector::eliminate(Points x, int path, int lanes, PathRow* scratch) {
  // Each lane is one path; the lanes run in lockstep, so that one path's chain of divisions
  // overlaps the others' (each lane's arithmetic is its own: the same bits as one at a time).
  int first[kLanes], count[kLanes];
  int longest = 0;
  for (int l = 0; l < lanes; ++l) {
    first[l] = pathStart_[path + l];
    count[l] = pathStart_[path + l + 1] - first[l];
    longest = std::max(longest, count[l]);
  }
  // Thomas: rows k and k + 1 share particle j_k; (J W Jᵀ)_{k,k+1} = -w_{j_k} n_k·n_{k+1}, row k
  // scaled by (1 + γ_k). Forward elimination leaves c'_k in super and d'_k in rhs.
  double cPrev[kLanes] = {}, dPrev[kLanes] = {}, dotPrev[kLanes] = {};  // dotPrev = n_{k-1}·n_k
  for (int q = 0; q < longest; ++q)
    for (int l = 0; l < lanes; ++l) {
      if (q >= count[l]) continue;
      PathRow* s = scratch + l * longestPath_;
      const Row& r = rows_[first[l] + q];
      PathRow& o = s[q];
      const double g = o.gamma;
      const double dotNext = q + 1 < count[l] ? o.n.dot(s[q + 1].n) : 0.0;
      const double sub = -(1.0 + g) * w_[r.i] * dotPrev[l];
      const double sup = -(1.0 + g) * w_[r.j] * dotNext;
      dotPrev[l] = dotNext;
      const double inverse = 1.0 / (o.super - sub * cPrev[l]);
      cPrev[l] = o.super = sup * inverse;
      dPrev[l] = o.rhs = (o.rhs - sub * dPrev[l]) * inverse;
    }
  // Back substitution, λ kept <= 0 on unilateral rows, and x += W Jᵀ Δλ (the lanes' paths
  // share no particle that moves).
  double next[kLanes] = {};
  for (int t = 0; t < longest; ++t)
    for (int l = 0; l < lanes; ++l) {
      const int q = count[l] - 1 - t;
      if (q < 0) continue;
      const Row& r = rows_[first[l] + q];
      const PathRow& o = scratch[l * longestPath_ + q];
      double& lambda = lambda_[first[l] + q];
      const double dl = o.rhs - o.super * next[l];
      next[l] = dl;
      double applied = dl;
      if (materials_[r.material].unilateral) applied = std::min(lambda + dl, 0.0) - lambda;
      lambda += applied;
      x.col(r.i) += (w_[r.i] * applied) * o.n;
      x.col(r.j) -= (w_[r.j] * applied) * o.n;
    }
}

}  // namespace a3
