#include "constraints/distance_projector.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "parallel/parallel_for.h"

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

  const std::size_t m = ordered.size();
  for (auto* v : {&i_, &j_}) v->assign(m, 0);
  for (auto* v : {&rest_, &compliance_, &damping_, &wi_, &wj_, &lambda_, &super_, &rhs_, &gamma_})
    v->assign(m, 0.0);
  unilateral_.assign(m, 0);
  n_.setZero(3, static_cast<Eigen::Index>(m));
  for (std::size_t k = 0; k < m; ++k) {
    const DistanceRow& r = ordered[k];
    i_[k] = r.i;
    j_[k] = r.j;
    rest_[k] = r.rest;
    compliance_[k] = r.compliance;
    damping_[k] = r.damping;
    wi_[k] = w[r.i];
    wj_[k] = w[r.j];
    unilateral_[k] = r.unilateral;
  }
}

DistanceRow DistanceProjector::row(int k) const {
  return {i_[k], j_[k], rest_[k], compliance_[k], damping_[k], unilateral_[k] != 0};
}

void DistanceProjector::begin(double h, Points x) {
  // λ_k ← kWarmStart (h / h_last)² λ_k on the rigid rows, 0 on the others; x += W Jᵀ λ.
  const double carry = kWarmStart * h * h * invH2_;  // 0 before the first substep
  invH_ = 1.0 / h;
  invH2_ = invH_ * invH_;
  for (std::size_t k = 0; k < lambda_.size(); ++k) {
    double& l = lambda_[k];
    if (l == 0.0) continue;
    l = compliance_[k] == 0.0 ? carry * l : 0.0;
    if (l == 0.0) continue;
    const Eigen::Vector3d d = x.col(i_[k]) - x.col(j_[k]);
    const double len = d.norm();
    if (len == 0.0) {
      l = 0.0;
      continue;
    }
    x.col(i_[k]) += (wi_[k] * l / len) * d;
    x.col(j_[k]) -= (wj_[k] * l / len) * d;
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
  for (int p = begin; p < end; ++p) solvePath(x, x0, pathStart_[p], pathStart_[p + 1]);
}

void DistanceProjector::solvePath(Points x, ConstPoints x0, int first, int last) {
  // The rows at x: n_k, the right-hand side -C - α̃ λ - γ n·(Δx_i - Δx_j), and the diagonal
  // (1 + γ)(w_i + w_j) + α̃ (kept in super_ until the elimination needs it); an inactive row
  // (a slack unilateral one, or one of zero length) is Δλ = 0: n = 0, diagonal 1.
  for (int k = first; k < last; ++k) {
    const int a = i_[k], b = j_[k];
    const Eigen::Vector3d d = x.col(a) - x.col(b);
    const double len = d.norm();
    const double c = len - rest_[k];
    const double alpha = compliance_[k];
    if (len == 0.0 || (unilateral_[k] && c <= 0.0 && lambda_[k] == 0.0)) {
      n_.col(k).setZero();
      rhs_[k] = 0.0;
      super_[k] = 1.0;
      gamma_[k] = 0.0;
      continue;
    }
    const Eigen::Vector3d n = d / len;
    n_.col(k) = n;
    const double at = alpha * invH2_;              // α̃ = α / h²
    const double g = alpha * damping_[k] * invH_;  // γ = α c / h
    gamma_[k] = g;
    double rate = 0.0;
    if (g != 0.0) rate = n.dot((x.col(a) - x0.col(a)) - (x.col(b) - x0.col(b)));
    rhs_[k] = -c - at * lambda_[k] - g * rate;
    super_[k] = (1.0 + g) * (wi_[k] + wj_[k]) + at;
  }
  // Thomas: rows k and k + 1 share particle j_k; (J W Jᵀ)_{k,k+1} = -w_{j_k} n_k·n_{k+1}, row k
  // scaled by (1 + γ_k). Forward elimination leaves c'_k in super_ and d'_k in rhs_.
  double cPrev = 0.0, dPrev = 0.0, dotPrev = 0.0;  // dotPrev = n_{k-1}·n_k
  for (int k = first; k < last; ++k) {
    const double g = gamma_[k];
    const double diag = super_[k];
    const double dotNext = k + 1 < last ? n_.col(k).dot(n_.col(k + 1)) : 0.0;
    const double sub = -(1.0 + g) * wi_[k] * dotPrev;
    const double sup = -(1.0 + g) * wj_[k] * dotNext;
    dotPrev = dotNext;
    const double inverse = 1.0 / (diag - sub * cPrev);
    cPrev = super_[k] = sup * inverse;
    dPrev = rhs_[k] = (rhs_[k] - sub * dPrev) * inverse;
  }
  // Back substitution, λ kept <= 0 on unilateral rows, and x += W Jᵀ Δλ.
  double next = 0.0;
  for (int k = last - 1; k >= first; --k) {
    const double dl = rhs_[k] - super_[k] * next;
    next = dl;
    double applied = dl;
    if (unilateral_[k]) applied = std::min(lambda_[k] + dl, 0.0) - lambda_[k];
    lambda_[k] += applied;
    x.col(i_[k]) += (wi_[k] * applied) * n_.col(k);
    x.col(j_[k]) -= (wj_[k] * applied) * n_.col(k);
  }
}

}  // namespace a3
