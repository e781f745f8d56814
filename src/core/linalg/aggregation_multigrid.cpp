#include "linalg/aggregation_multigrid.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <tuple>

namespace a3 {

namespace {
using Block = Eigen::Matrix3d;

// The nodes' coupling while the hierarchy is built: a block per node (its translation's
// diagonal block) and per pair of coupled nodes i < j (their translations' block), each once.
struct Graph {
  int n = 0;
  std::vector<Block> diagonal;
  struct Edge {
    int i, j;
    Block B;
  };
  std::vector<Edge> edges;
};

// Pᵀ A P for the piecewise-constant P of `aggregate` (-1: the node joins none).
Graph coarsen(const Graph& g, const std::vector<int>& aggregate, int coarse) {
  Graph c;
  c.n = coarse;
  c.diagonal.assign(coarse, Block::Zero());
  for (int i = 0; i < g.n; ++i)
    if (aggregate[i] >= 0) c.diagonal[aggregate[i]] += g.diagonal[i];
  std::vector<Graph::Edge> edges;
  for (const Graph::Edge& e : g.edges) {
    const int I = aggregate[e.i], J = aggregate[e.j];
    if (I < 0 || J < 0) continue;
    if (I == J)
      c.diagonal[I] += e.B + e.B.transpose();
    else if (I < J)
      edges.push_back({I, J, e.B});
    else
      edges.push_back({J, I, e.B.transpose()});
  }
  std::sort(edges.begin(), edges.end(), [](const Graph::Edge& a, const Graph::Edge& b) {
    return std::tie(a.i, a.j) < std::tie(b.i, b.j);
  });
  for (const Graph::Edge& e : edges)
    if (!c.edges.empty() && c.edges.back().i == e.i && c.edges.back().j == e.j)
      c.edges.back().B += e.B;
    else
      c.edges.push_back(e);
  return c;
}

// Pairwise matching: each node in turn (not excluded, not matched yet) with its unmatched
// neighbour of strongest coupling s_ij = ||A_ij||_F / sqrt(tr A_ii tr A_jj), if that is at
// least a quarter of its strongest coupling to anyone; else alone. Returns the number of
// pairs and singles; aggregate[i] is i's (-1 for excluded nodes).
int pairUp(const Graph& g, const std::vector<char>& excluded, std::vector<int>& aggregate) {
  std::vector<std::vector<std::pair<int, double>>> neighbours(g.n);
  for (const Graph::Edge& e : g.edges) {
    const double scale =
        std::sqrt(std::max(g.diagonal[e.i].trace(), 0.0) * std::max(g.diagonal[e.j].trace(), 0.0));
    const double s = scale > 0.0 ? e.B.norm() / scale : 0.0;
    if (!(s > 0.0)) continue;
    neighbours[e.i].push_back({e.j, s});
    neighbours[e.j].push_back({e.i, s});
  }
  aggregate.assign(g.n, -1);
  int count = 0;
  for (int i = 0; i < g.n; ++i) {
    if (excluded[i] || aggregate[i] >= 0) continue;
    double strongest = 0.0;
    for (const auto& [j, s] : neighbours[i])
      if (!excluded[j]) strongest = std::max(strongest, s);
    int best = -1;
    double bestStrength = 0.25 * strongest;
    for (const auto& [j, s] : neighbours[i])
      if (!excluded[j] && aggregate[j] < 0 && s >= bestStrength && (best < 0 || s > bestStrength)) {
        best = j;
        bestStrength = s;
      }
    aggregate[i] = count;
    if (best >= 0) aggregate[best] = count;
    ++count;
  }
  return count;
}

// S with S θ = θ × d: a member's displacement under its aggregate's rotation θ.
Block rotationOf(const Eigen::Vector3d& d) {
  Block S;
  S << 0, d.z(), -d.y(), -d.z(), 0, d.x(), d.y(), -d.x(), 0;
  return S;
}

using Vector = Eigen::Map<Eigen::VectorXd>;
using ConstVector = Eigen::Map<const Eigen::VectorXd>;
}  // namespace

void AggregationMultigrid::build(const SymmetricBlockMatrix& A, ConstPoints x,
                                 const std::vector<char>& excluded) {
  levels_.clear();
  levels_.emplace_back();
  levels_[0].n = A.blockRows();
  levels_[0].position = x;
  fine_ = &A;
  lastExact_ = false;
  for (int k = 0;; ++k) {
    if (levels_[k].n <= kDense) {
      lastExact_ = true;
      break;
    }
    int coarse = 0;
    const std::vector<int> composed = aggregateNodes(k, excluded, coarse);
    if (coarse == 0 || 2 * coarse > 0.8 * levels_[k].n) break;  // not shrinking: smooth here
    addCoarseLevel(k, composed, coarse);
    if (levels_.size() >= 24) break;
  }
  sizeScratch();
  refresh(A, x);
}

// Per node of level k, its aggregate (-1: none) after the passes of pairing along A_k's
// translations, and their number `coarse`.
std::vector<int> AggregationMultigrid::aggregateNodes(int k, const std::vector<char>& excluded,
                                                      int& coarse) const {
  // The nodes' graph: on level 0 the particles, below the translations.
  const SymmetricBlockMatrix& Ak = matrix(k);
  const int nodes = k == 0 ? levels_[k].n : levels_[k].n / 2;
  Graph g;
  g.n = nodes;
  g.diagonal.resize(nodes);
  for (int N = 0; N < nodes; ++N) g.diagonal[N] = Ak.diagonal(k == 0 ? N : 2 * N);
  for (int s = 0; s < Ak.upperBlocks(); ++s) {
    const int i = Ak.upperRow(s), j = Ak.upperColumn(s);
    if (isRotation(k, i) || isRotation(k, j) || nodeOf(k, i) == nodeOf(k, j)) continue;
    g.edges.push_back({nodeOf(k, i), nodeOf(k, j), Ak.upper(s)});
  }
  std::sort(g.edges.begin(), g.edges.end(), [](const Graph::Edge& a, const Graph::Edge& b) {
    return std::tie(a.i, a.j) < std::tie(b.i, b.j);
  });
  // Passes of pairing: aggregates of at most 2^passes nodes (eight particles on the finest
  // level, four nodes below: a node has twice a particle's unknowns).
  std::vector<int> composed(nodes), pass;
  for (int N = 0; N < nodes; ++N) composed[N] = N;
  coarse = nodes;
  Graph current = g;
  std::vector<char> out = k == 0 ? excluded : std::vector<char>(nodes, 0);
  const int passes = k == 0 ? kFinestPasses : kPasses;
  for (int t = 0; t < passes; ++t) {
    coarse = pairUp(current, out, pass);
    for (int N = 0; N < nodes; ++N) composed[N] = composed[N] >= 0 ? pass[composed[N]] : -1;
    current = coarsen(current, pass, coarse);
    out.assign(coarse, 0);
  }
  return composed;
}

// Level k + 1 from the aggregates `composed` of level k's nodes: its pattern, where level k's
// products land on it, its positions and its values.
void AggregationMultigrid::addCoarseLevel(int k, const std::vector<int>& composed, int coarse) {
  const int nodes = k == 0 ? levels_[k].n : levels_[k].n / 2;
  Level next;
  next.n = 2 * coarse;
  {
    Level& L = levels_[k];
    L.aggregate.assign(nodes, -1);
    L.members.assign(coarse, 0);
    for (int N = 0; N < nodes; ++N)
      if (composed[N] >= 0) ++L.members[L.aggregate[N] = composed[N]];
  }
  coarsePattern(k, next);
  productTargets(k, next);
  levels_.push_back(std::move(next));
  // The next level's values, for its own aggregation.
  levels_[k].offset.resize(3, levels_[k].n);
  levels_[k + 1].position.resize(3, levels_[k + 1].n);
  placeNodes(k);
  restrictMatrix(k);
}

// The coarse particle the term (0: translation, 1: rotation) of level k's particle p lands on:
// translation 2I, rotation 2I + 1 of its aggregate I (-1: none).
int AggregationMultigrid::coarseOf(int k, int p, int term) const {
  const int I = levels_[k].aggregate[nodeOf(k, p)];
  if (I < 0 || (term == 0 && isRotation(k, p))) return -1;
  return 2 * I + term;
}

// next's pattern: a block between every two coarse particles a product of level k lands on.
void AggregationMultigrid::coarsePattern(int k, Level& next) const {
  const Level& L = levels_[k];
  const SymmetricBlockMatrix& Ak = matrix(k);
  next.pattern.beginPattern(next.n);
  auto record = [&](int a, int b) {
    if (a >= 0 && b >= 0 && a != b) {
      next.pattern.addDx(a, b, Block::Zero());
      next.pattern.addDx(b, a, Block::Zero());
    }
  };
  for (int i = 0; i < L.n; ++i) record(coarseOf(k, i, 0), coarseOf(k, i, 1));
  for (int s = 0; s < Ak.upperBlocks(); ++s)
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        record(coarseOf(k, Ak.upperRow(s), a), coarseOf(k, Ak.upperColumn(s), b));
  next.pattern.endPattern();
  next.own.setPattern(next.pattern);
}

// Level k's diagonalTarget and upperTarget: where each product of its blocks with the
// prolongation lands on next (see kDropped).
void AggregationMultigrid::productTargets(int k, const Level& next) {
  const Level& L = levels_[k];
  const SymmetricBlockMatrix& Ak = matrix(k);
  auto target = [&](int a, int b) {
    if (a < 0 || b < 0) return kDropped;
    if (a == b) return kOnDiagonal - a;
    const int slot = next.own.upperSlot(next.pattern.find(std::min(a, b), std::max(a, b)));
    return a < b ? slot : slot + kTransposed;
  };
  std::vector<int> diagonalTarget(3 * L.n), upperTarget(4 * Ak.upperBlocks());
  for (int i = 0; i < L.n; ++i) {
    diagonalTarget[3 * i] = target(coarseOf(k, i, 0), coarseOf(k, i, 0));
    diagonalTarget[3 * i + 1] = target(coarseOf(k, i, 0), coarseOf(k, i, 1));
    diagonalTarget[3 * i + 2] = target(coarseOf(k, i, 1), coarseOf(k, i, 1));
  }
  for (int s = 0; s < Ak.upperBlocks(); ++s)
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        upperTarget[4 * s + 2 * a + b] =
            target(coarseOf(k, Ak.upperRow(s), a), coarseOf(k, Ak.upperColumn(s), b));
  levels_[k].diagonalTarget = std::move(diagonalTarget);
  levels_[k].upperTarget = std::move(upperTarget);
}

// Every level's smoother, scratch and vectors at its size, and the last level's dense matrix.
void AggregationMultigrid::sizeScratch() {
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    Level& L = levels_[k];
    const int m = 3 * L.n;
    L.smoother.assign(9 * static_cast<std::size_t>(L.n), 0.0);
    L.coupling.assign(6 * static_cast<std::size_t>(L.n), 0.0);
    L.position.resize(3, L.n);
    L.offset.resize(3, L.n);
    for (Eigen::VectorXd* v : {&L.r, &L.e, &L.t}) v->setZero(m);
  }
  if (lastExact_) dense_.setZero(3 * levels_.back().n, 3 * levels_.back().n);
}

// The centre of an aggregate is the mean of its members' positions (a node's: its
// translation's); a member's offset is its position less that centre.
void AggregationMultigrid::placeNodes(int k) {
  Level& L = levels_[k];
  Level& C = levels_[k + 1];
  C.position.setZero();
  for (int p = 0; p < L.n; ++p) {
    if (isRotation(k, p)) continue;
    const int I = L.aggregate[nodeOf(k, p)];
    if (I >= 0) C.position.col(2 * I) += L.position.col(p);
  }
  for (int I = 0; I < C.n / 2; ++I) {
    C.position.col(2 * I) /= L.members[I];
    C.position.col(2 * I + 1) = C.position.col(2 * I);
  }
  for (int p = 0; p < L.n; ++p) {
    const int I = L.aggregate[nodeOf(k, p)];
    L.offset.col(p) = I >= 0 ? Eigen::Vector3d(L.position.col(p) - C.position.col(2 * I))
                             : Eigen::Vector3d::Zero();
  }
}

// A_c = Pᵀ A P, block by block: a block B between members p and q lands, for each pair of
// their terms (a translation member moves by T + S θ, S = rotationOf(offset); a rotation
// member by θ), on the coarse block of those terms as G_pᵀ B G_q.
void AggregationMultigrid::restrictMatrix(int k) {
  const Level& L = levels_[k];
  const SymmetricBlockMatrix& A = matrix(k);
  SymmetricBlockMatrix& next = levels_[k + 1].own;
  next.setZero();
  auto add = [&](int target, const Block& X, bool symmetrize) {
    if (target == kDropped) return;
    if (target <= kOnDiagonal)
      next.addDiagonal(kOnDiagonal - target, symmetrize ? Block(X + X.transpose()) : X);
    else if (target >= kTransposed)
      next.addUpper(target - kTransposed, X.transpose());
    else
      next.addUpper(target, X);
  };
  auto rotationTerm = [&](int p) {
    return isRotation(k, p) ? Block(Block::Identity()) : rotationOf(L.offset.col(p));
  };
  for (int p = 0; p < L.n; ++p) {
    const Block D = A.diagonal(p), S = rotationTerm(p);
    add(L.diagonalTarget[3 * p], D, false);
    add(L.diagonalTarget[3 * p + 1], D * S, false);
    add(L.diagonalTarget[3 * p + 2], S.transpose() * D * S, false);
  }
  for (int s = 0; s < A.upperBlocks(); ++s) {
    const int* target = &L.upperTarget[4 * s];
    if (target[3] == kDropped) continue;  // an excluded member: no term at all
    const int p = A.upperRow(s), q = A.upperColumn(s);
    const Block B = A.upper(s), Sp = rotationTerm(p), Sq = rotationTerm(q);
    const Block BSq = B * Sq;
    add(target[0], B, true);
    add(target[1], BSq, true);
    add(target[2], Sp.transpose() * B, true);
    add(target[3], Sp.transpose() * BSq, true);
  }
  // A rotation the members cannot express (about the line of collinear members, or any
  // rotation of a single member) has a zero row: a tiny diagonal keeps the level invertible
  // (its right-hand side there is zero, so the correction is too).
  for (int I = 1; I < next.blockRows(); I += 2) {
    const Block D = next.diagonal(I);
    const double trace = D.trace();
    next.addDiagonal(
        I, trace > 0.0 ? Block(1e-9 * trace * Block::Identity()) : Block(Block::Identity()));
  }
}

// M_i = A_ii + diag(c_i), c_ia = Σ_{j≠i} Σ_b |A_ij(a, b)| sqrt(w_ia / w_jb), w_ia = A_ii(a, a):
// for any vector, Σ_{i≠j} e_iᵀ A_ij e_j <= Σ_{i≠j} Σ_ab |A_ij(a, b)| |e_ia| |e_jb| and, by
// |e_ia| |e_jb| <= (sqrt(w_ia/w_jb) e_ia² + sqrt(w_jb/w_ia) e_jb²) / 2, that is at most
// Σ_ia c_ia e_ia²: eᵀ (M - A) e >= 0. Component by component, so that a spring, which couples
// only the components along it, does not damp the sweep of the others.
void AggregationMultigrid::buildSmoother(int k) {
  Level& L = levels_[k];
  const SymmetricBlockMatrix& A = matrix(k);
  const std::size_t n = L.n;
  // sqrt(w) and 1 / sqrt(w) per unknown first (in coupling's storage), then the sums (in
  // L.t's), with products only: |A_ij(a, b)| sqrt(w_ia) / sqrt(w_jb) to row (i, a), and
  // |A_ij(a, b)| sqrt(w_jb) / sqrt(w_ia) to row (j, b).
  double* root = L.coupling.data();
  double* inverseRoot = root + 3 * n;
  double* sum = L.t.data();
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      const double w = A.diagonal(static_cast<int>(i))(a, a);
      root[a * n + i] = w > 0.0 ? std::sqrt(w) : 1.0;
      inverseRoot[a * n + i] = 1.0 / root[a * n + i];
      sum[a * n + i] = 0.0;
    }
  for (int s = 0; s < A.upperBlocks(); ++s) {
    const std::size_t i = A.upperRow(s), j = A.upperColumn(s);
    const Block B = A.upper(s);
    double column[3] = {0.0, 0.0, 0.0};  // Σ_a |A_ij(a, b)| / sqrt(w_ia)
    for (int a = 0; a < 3; ++a) {
      double row = 0.0;  // Σ_b |A_ij(a, b)| / sqrt(w_jb)
      for (int b = 0; b < 3; ++b) {
        const double x = std::abs(B(a, b));
        row += x * inverseRoot[b * n + j];
        column[b] += x * inverseRoot[a * n + i];
      }
      sum[a * n + i] += row * root[a * n + i];
    }
    for (int b = 0; b < 3; ++b) sum[b * n + j] += column[b] * root[b * n + j];
  }
  for (std::size_t i = 0; i < n; ++i) {
    Block M = A.diagonal(i);
    for (int a = 0; a < 3; ++a) M(a, a) += sum[a * n + i];
    const Block inverse = blockInverse(M);
    for (int e = 0; e < 9; ++e) L.smoother[e * n + i] = inverse(e / 3, e % 3);
  }
}

void AggregationMultigrid::factorizeLast() {
  const int k = levels() - 1, n = levels_[k].n;
  const SymmetricBlockMatrix& A = matrix(k);
  dense_.setZero();
  for (int i = 0; i < n; ++i) {
    const Block D = A.diagonal(i);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) dense_(a * n + i, c * n + i) = D(a, c);
  }
  for (int s = 0; s < A.upperBlocks(); ++s) {
    const int i = A.upperRow(s), j = A.upperColumn(s);
    const Block B = A.upper(s);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) {
        dense_(a * n + i, c * n + j) = B(a, c);
        dense_(c * n + j, a * n + i) = B(a, c);
      }
  }
  ldlt_.compute(dense_);
}

void AggregationMultigrid::refresh(const SymmetricBlockMatrix& A, ConstPoints x) {
  fine_ = &A;
  levels_[0].position = x;
  for (int k = 0; k < levels(); ++k) {
    if (k + 1 < levels()) {
      placeNodes(k);
      restrictMatrix(k);
    }
    buildSmoother(k);
  }
  if (lastExact_) factorizeLast();
}

void AggregationMultigrid::smooth(int k, const double* r, double* e, bool fromZero) {
  Level& L = levels_[k];
  const std::size_t n = L.n;
  const double* t = r;
  if (!fromZero) {
    // t = r - A e
    matrix(k).multiply(e, L.t.data());
    for (std::size_t i = 0; i < 3 * n; ++i) L.t[i] = r[i] - L.t[i];
    t = L.t.data();
  }
  const double* M = L.smoother.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double tx = t[i], ty = t[n + i], tz = t[2 * n + i];
    const double ex = M[i] * tx + M[n + i] * ty + M[2 * n + i] * tz;
    const double ey = M[3 * n + i] * tx + M[4 * n + i] * ty + M[5 * n + i] * tz;
    const double ez = M[6 * n + i] * tx + M[7 * n + i] * ty + M[8 * n + i] * tz;
    if (fromZero) {
      e[i] = ex, e[n + i] = ey, e[2 * n + i] = ez;
    } else {
      e[i] += ex, e[n + i] += ey, e[2 * n + i] += ez;
    }
  }
}

// rc = Pᵀ t: a translation member adds t to its aggregate's T and Sᵀ t = offset × t to its
// θ; a rotation member adds t to θ.
void AggregationMultigrid::restrictVector(int k, const double* t, double* rc) const {
  const Level& L = levels_[k];
  const int n = L.n, nc = levels_[k + 1].n;
  std::fill(rc, rc + 3 * nc, 0.0);
  for (int p = 0; p < n; ++p) {
    const int I = L.aggregate[nodeOf(k, p)];
    if (I < 0) continue;
    const Eigen::Vector3d tp(t[p], t[n + p], t[2 * n + p]);
    Eigen::Vector3d theta = tp;
    if (!isRotation(k, p)) {
      for (int a = 0; a < 3; ++a) rc[a * nc + 2 * I] += tp[a];
      theta = L.offset.col(p).cross(tp);
    }
    for (int a = 0; a < 3; ++a) rc[a * nc + 2 * I + 1] += theta[a];
  }
}

// e += P ec: a translation member moves by T + θ × offset, a rotation member by θ.
void AggregationMultigrid::prolongAdd(int k, const double* ec, double* e) const {
  const Level& L = levels_[k];
  const int n = L.n, nc = levels_[k + 1].n;
  for (int p = 0; p < n; ++p) {
    const int I = L.aggregate[nodeOf(k, p)];
    if (I < 0) continue;
    const Eigen::Vector3d theta(ec[2 * I + 1], ec[nc + 2 * I + 1], ec[2 * nc + 2 * I + 1]);
    Eigen::Vector3d move = theta;
    if (!isRotation(k, p))
      move = Eigen::Vector3d(ec[2 * I], ec[nc + 2 * I], ec[2 * nc + 2 * I]) +
             theta.cross(L.offset.col(p));
    for (int a = 0; a < 3; ++a) e[a * n + p] += move[a];
  }
}

void AggregationMultigrid::cycle(int k, const double* r, double* e) {
  Level& L = levels_[k];
  const int n = L.n;
  if (k == levels() - 1) {
    if (lastExact_) {
      Vector(e, 3 * n) = ldlt_.solve(ConstVector(r, 3 * n));
    } else {
      smooth(k, r, e, true);
      smooth(k, r, e, false);
    }
    return;
  }
  smooth(k, r, e, true);
  // The residual t = r - A e, restricted.
  matrix(k).multiply(e, L.t.data());
  for (int i = 0; i < 3 * n; ++i) L.t[i] = r[i] - L.t[i];
  Level& C = levels_[k + 1];
  restrictVector(k, L.t.data(), C.r.data());
  cycle(k + 1, C.r.data(), C.e.data());
  prolongAdd(k, C.e.data(), e);
  smooth(k, r, e, false);
}

void AggregationMultigrid::apply(const SymmetricBlockMatrix& A, const double* r, double* s) {
  fine_ = &A;
  cycle(0, r, s);
}

Eigen::MatrixXd AggregationMultigrid::smoother(int k) const {
  const Level& L = levels_[k];
  const int n = L.n;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int i = 0; i < n; ++i) {
    Block inverse;
    for (int e = 0; e < 9; ++e) inverse(e / 3, e % 3) = L.smoother[e * n + i];
    const Block Mi = inverse.inverse();
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) M(a * n + i, c * n + i) = Mi(a, c);
  }
  return M;
}

Eigen::MatrixXd AggregationMultigrid::prolongation(int k) const {
  const int n = levels_[k].n, nc = levels_[k + 1].n;
  Eigen::MatrixXd P(3 * n, 3 * nc);
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(3 * nc), column(3 * n);
  for (int c = 0; c < 3 * nc; ++c) {
    unit[c] = 1.0;
    column.setZero();
    prolongAdd(k, unit.data(), column.data());
    P.col(c) = column;
    unit[c] = 0.0;
  }
  return P;
}

}  // namespace a3
