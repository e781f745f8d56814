#include "projections/strain_limit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "forces/springs.h"
#include "linalg/gauss_newton.h"
#include "parallel/thread_scratch.h"

namespace a3 {

namespace {
// The tags of the projection's sets of thread scratch (thread_scratch.h): the positions at
// the start, a sweep's summed corrections and the positions before the last sweep (3n each),
// and the corrections' summed weights (n).
struct StartAndDelta;
struct Count;
struct ExactParticles;
struct ExactRows;
struct ExactHeld;

// The relative compliance of the exact stage's solve, J W Jᵀ + ε D: the springs held at their
// limit can be redundant (a quad of four structural and two shear springs is rigid), and
// their lengths consistent, so ε only keeps the matrix definite.
constexpr double kCompliance = 1e-12;

thread_local StrainLimit::Stats lastOnThisThread;

// The exact stage's scratch on the calling thread, grown to m springs and n particles: the
// held springs, a flag per spring and their rows; the rows solver's spread and the best
// positions (3n each); per held spring the right-hand side -C, δ and the solver's D, P⁻¹, r,
// z, p, q.
struct ExactScratch {
  int* held;
  char* isHeld;
  ConstraintRow* rows;
  std::array<double*, 2> particles;
  std::array<double*, 8> perRow;
};
ExactScratch exactScratch(int m, Eigen::Index n) {
  return {threadScratch<ExactHeld, 1, int>(m)[0], threadScratch<ExactHeld, 1, char>(m)[0],
          threadScratch<ExactHeld, 1, ConstraintRow>(m)[0], threadScratch<ExactParticles, 2>(3 * n),
          threadScratch<ExactRows, 8>(m)};
}
}  // namespace

const StrainLimit::Stats& StrainLimit::lastStats() { return lastOnThisThread; }

StrainLimit::StrainLimit(const Springs& springs, const Eigen::VectorXd& inverseMasses,
                         const StrainLimitParams& p)
    : p_(p), w_(inverseMasses.data(), inverseMasses.data() + inverseMasses.size()) {
  for (int s = 0; s < springs.size(); ++s) {
    const SpringKind kind = springs.kind(s);
    if (kind != SpringKind::kStructural && !(p.shear && kind == SpringKind::kShear)) continue;
    const int a = springs.first(s), b = springs.second(s);
    const double wa = inverseMasses[a], wb = inverseMasses[b];
    if (wa + wb == 0) continue;  // both ends pinned: nothing can move
    // A spring of rest length 0 has no strain to limit ((|d| - r) / r is undefined); every
    // length would be beyond its limit of 0, and the sweeps would never end early.
    if (!(springs.restLength(s) > 0)) continue;
    addLimited(a, b, springs.restLength(s), wa, wb);
  }
  springs_ = static_cast<int>(i_.size());
  if (p.tethers) addTethers(inverseMasses);
}

void StrainLimit::addLimited(int a, int b, double rest, double wa, double wb) {
  i_.push_back(a);
  j_.push_back(b);
  rest_.push_back(rest);
  limit_.push_back((1.0 + p_.max) * rest);
  limit2_.push_back(limit_.back() * limit_.back());
  wi_.push_back(wa / (wa + wb));
  wj_.push_back(wb / (wa + wb));
}

namespace {

constexpr int kNearest = 4;    // pinned particles kept per particle, when equally near
constexpr double kTie = 1e-9;  // paths this close in length (relative) are equally near

/// A limited spring seen from one end: the other end and its rest length.
struct Edge {
  int to;
  double length;
};

/// g_i of each particle (infinity when no pinned particle is reached), and its nearest pinned
/// particles: the first count[i] of pins[i].
struct NearestPins {
  std::vector<double> g;
  std::vector<std::array<int, kNearest>> pins;
  std::vector<int> count;
};

/// g_i by Dijkstra over `edges` from every pinned particle at once, with the pins at the ends
/// of the paths within kTie of it.
NearestPins nearestPins(const std::vector<std::vector<Edge>>& edges,
                        const Eigen::VectorXd& inverseMasses) {
  const int n = static_cast<int>(inverseMasses.size());
  const double inf = std::numeric_limits<double>::infinity();
  NearestPins near{std::vector<double>(n, inf), std::vector<std::array<int, kNearest>>(n),
                   std::vector<int>(n, 0)};
  std::vector<double>& g = near.g;
  std::vector<std::array<int, kNearest>>& nearest = near.pins;
  std::vector<int>& nearestCount = near.count;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (int i = 0; i < n; ++i)
    if (inverseMasses[i] == 0 && !edges[i].empty()) {
      g[i] = 0.0;
      nearest[i][0] = i;
      nearestCount[i] = 1;
      queue.push({0.0, i});
    }
  std::vector<char> done(n, 0);
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (done[u]) continue;
    done[u] = 1;
    for (const Edge& e : edges[u]) {
      const int v = e.to;
      if (done[v] || inverseMasses[v] == 0) continue;
      const double through = d + e.length;
      if (through < g[v] * (1 - kTie)) {
        g[v] = through;
        nearest[v] = nearest[u];
        nearestCount[v] = nearestCount[u];
        queue.push({through, v});
      } else if (through <= g[v] * (1 + kTie)) {
        for (int k = 0; k < nearestCount[u]; ++k) {
          int* const first = nearest[v].data();
          int* const last = first + nearestCount[v];
          if (std::find(first, last, nearest[u][k]) == last && nearestCount[v] < kNearest)
            nearest[v][nearestCount[v]++] = nearest[u][k];
        }
      }
    }
  }
  return near;
}

}  // namespace

// g_i, the length of the shortest path from particle i to a pinned particle (w = 0) through
// the limited springs at rest, by Dijkstra from every pinned particle at once, and which
// pinned particles are that near (the ends of the shortest paths, to 1e-9 of g_i: both pins
// for a particle on a symmetric cloth's mirror line, so that its tethers keep it there). If
// every limited spring is within its limit, |x_i - x_p| <= Σ |d| <= (1 + max) g_i along the
// path, so a tether |x_i - x_p| <= (1 + max) g_i forbids nothing the limit allows; but it
// takes the whole chain's stretch back in one sweep, where the springs' sweeps move it one
// spring further each (a cloth of n x n particles hanging from its corners needs about n).
// A tether that would repeat a spring (i joined to p by one spring of that length) is left out.
void StrainLimit::addTethers(const Eigen::VectorXd& inverseMasses) {
  const int n = static_cast<int>(inverseMasses.size());
  std::vector<std::vector<Edge>> edges(n);
  for (int s = 0; s < springs_; ++s) {
    edges[i_[s]].push_back({j_[s], rest_[s]});
    edges[j_[s]].push_back({i_[s], rest_[s]});
  }
  NearestPins near = nearestPins(edges, inverseMasses);
  const std::vector<double>& g = near.g;
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    if (inverseMasses[i] == 0 || !(g[i] < inf)) continue;
    std::array<int, kNearest>& nearest = near.pins[i];
    std::sort(nearest.begin(), nearest.begin() + near.count[i]);
    for (int k = 0; k < near.count[i]; ++k) {
      const int p = nearest[k];
      const bool oneSpring = std::any_of(edges[i].begin(), edges[i].end(), [&](const Edge& e) {
        return e.to == p && e.length == g[i];
      });
      if (!oneSpring) addLimited(i, p, g[i], inverseMasses[i], 0.0);  // the pin does not move
    }
  }
}

// The views of a projection's sweeps, in the thread's scratch: the positions xs, a sweep's
// Σ |p_k| p_k (ds, 3n) and Σ |p_k| (cs, n) of the corrections p_k proposed to each particle, and
// the positions before the last sweep (previous, 3n), for Chebyshev's acceleration.
struct StrainLimit::Sweep {
  double* xs;
  double* ds;
  double* cs;
  double* previous;
  Eigen::Index n;
};

void StrainLimit::project(Points x, Points v, ConstPoints, double, double h) const {
  const int m = static_cast<int>(i_.size());  // springs, then tethers
  const Eigen::Index n = x.cols();
  // x at the start, for the velocity correction (after a step); a sweep's Σ |p_k| p_k and Σ |p_k|
  // of the corrections p_k proposed to each particle; x before the last sweep, for Chebyshev's
  // acceleration: the thread's scratch.
  const auto [startData, deltaData, previousData] = threadScratch<StartAndDelta, 3>(3 * n);
  Points start(startData, 3, n);
  double* const cs = threadScratch<Count, 1>(n)[0];
  if (h > 0) start = x;
  // The exact stage's scratch grown now, before the first step that needs it: none later.
  if (p_.exact) exactScratch(m, n);
  Stats stats;
  const bool clear = sweeps(Sweep{x.data(), deltaData, cs, previousData, n}, stats);
  if (p_.exact && !clear) holdExactly(x, stats);
  lastOnThisThread = stats;
  // The velocities the corrected positions imply: v += Δx / h (Provot's inverse dynamics), so
  // that the velocity which carried a particle beyond the limit does not carry it there again.
  if (h > 0) v += (x - start) / h;
}

bool StrainLimit::sweeps(const Sweep& sw, Stats& stats) const {
  // Chebyshev's semi-iterative acceleration (Wang 2015, "A Chebyshev semi-iterative approach
  // for accelerating projective and position-based dynamics"): after kChebyshevDelay plain
  // sweeps, x_{k+1} = x_{k-1} + ω_{k+1} (x̂_{k+1} - x_{k-1}), with x̂_{k+1} the plain sweep from
  // x_k, ω = 2 / (2 - ρ²) first and then ω_{k+1} = 4 / (4 - ρ² ω_k): the polynomial in the
  // sweep's iteration matrix that is smallest on [-ρ, ρ]. Element-wise, so it maps a
  // mirror-symmetric cloth to a mirror-symmetric one (though a ρ too near 1 makes the hanging
  // cloth's symmetric rest unstable: StrainLimitParams::chebyshev); a coordinate the sweeps
  // have not moved (a pin's) stays bit for bit.
  const double rho2 = p_.chebyshev * p_.chebyshev;
  double omega = 1.0;
  for (int sweep = 0; sweep < p_.iterations; ++sweep) {
    ++stats.sweeps;
    std::fill(sw.ds, sw.ds + 3 * sw.n, 0.0);
    std::fill(sw.cs, sw.cs + sw.n, 0.0);
    bool beyond = false;
    if (!proposeCorrections(sw, beyond)) return true;  // a sweep that finds none ends it
    if (rho2 > 0 && sweep >= kChebyshevDelay)
      omega = sweep == kChebyshevDelay ? 2.0 / (2.0 - rho2) : 4.0 / (4.0 - rho2 * omega);
    // x_{k-1} for the first accelerated sweep.
    if (rho2 > 0 && sweep + 1 == kChebyshevDelay) std::copy(sw.xs, sw.xs + 3 * sw.n, sw.previous);
    moveParticles(sw, omega);
    if (!beyond) break;
  }
  return false;
}

bool StrainLimit::proposeCorrections(const Sweep& sw, bool& beyond) const {
  // Jacobi sweeps: every spring beyond its limit proposes to move its ends (w_a/(w_a+w_b) and
  // w_b/(w_a+w_b) of its excess), all from the same positions, and each particle moves by
  // the mean of its proposals p_k weighted by their lengths, Σ |p_k| p_k / Σ |p_k| (over-relaxing
  // it, as Macklin et al. 2014 do, fed oscillations back through the velocity correction).
  // The order of the springs does not matter, so a mirror-symmetric cloth stays symmetric (a
  // Gauss-Seidel sweep would not), and the weights make the move a continuous function of the
  // positions: a spring that just reaches its limit proposes nothing and weighs nothing (a plain
  // mean would jump when a proposal appears).
  // One pass over the springs tests |d|² > L² and corrects only those beyond (a quarter to a
  // third of them on a hanging cloth), with raw pointers: the test and the correction share
  // the loads, and no list of the springs beyond is kept (a pass to find them, then a pass over
  // them, took twice the time). A sweep that finds none changes nothing and ends the projection.
  const int m = static_cast<int>(i_.size());
  const double* const xs = sw.xs;
  double* const ds = sw.ds;
  double* const cs = sw.cs;
  const int* const ia = i_.data();
  const int* const ja = j_.data();
  const double* const limit = limit_.data();
  const double* const limit2 = limit2_.data();
  const double* const wi = wi_.data();
  const double* const wj = wj_.data();
  const double beyondFactor = 1.0 + p_.tolerance;
  bool found = false;
  for (int s = 0; s < m; ++s) {
    const int a = 3 * ia[s], b = 3 * ja[s];
    const double dx = xs[a] - xs[b], dy = xs[a + 1] - xs[b + 1], dz = xs[a + 2] - xs[b + 2];
    const double len2 = (dx * dx + dy * dy) + dz * dz;
    if (len2 <= limit2[s]) continue;
    found = true;
    // x_a -= w_a/(w_a+w_b) (|d| - L) d/|d|, x_b += w_b/(w_a+w_b) (|d| - L) d/|d|: |d| = L.
    const double len = std::sqrt(len2);
    const double e = len - limit[s];  // the excess's length (no second root)
    const double q = e / len;
    const double ex = q * dx, ey = q * dy, ez = q * dz;  // the excess, (|d| - L) d/|d|
    const double pa = wi[s] * e, pb = wj[s] * e;         // |p_a|, |p_b|
    const double ca = pa * wi[s], cb = pb * wj[s];
    ds[a] -= ca * ex;
    ds[a + 1] -= ca * ey;
    ds[a + 2] -= ca * ez;
    ds[b] += cb * ex;
    ds[b + 1] += cb * ey;
    ds[b + 2] += cb * ez;
    cs[ia[s]] += pa;
    cs[ja[s]] += pb;
    beyond = beyond || len > beyondFactor * limit[s];
  }
  return found;
}

void StrainLimit::moveParticles(const Sweep& sw, double omega) const {
  // The plain sweep x̂ = x + Σ |p_k| p_k / Σ |p_k|, and with the acceleration
  // x_{k+1} = x_{k-1} + ω (x̂ - x_{k-1}), coordinate by coordinate.
  double* const xs = sw.xs;
  const double* const ds = sw.ds;
  const double* const cs = sw.cs;
  double* const previous = sw.previous;
  const bool accelerated = omega != 1.0;
  for (Eigen::Index i = 0; i < sw.n; ++i)
    for (int c = 0; c < 3; ++c) {
      const Eigen::Index k = 3 * i + c;
      const double plain = cs[i] > 0 ? xs[k] + ds[k] / cs[i] : xs[k];
      if (!accelerated) {
        xs[k] = plain;
        continue;
      }
      const double before = previous[k];
      previous[k] = xs[k];
      xs[k] = plain == before ? plain : before + omega * (plain - before);
    }
}

// The exact stage's views of the thread's scratch (ExactScratch), the held set and what the
// stop rule carries from one correction to the next.
struct StrainLimit::Exact {
  Exact(const ExactScratch& s, Eigen::Index n)
      : held(s.held),
        isHeld(s.isHeld),
        rows(s.rows),
        best(s.particles[1], 3, n),
        rhs(s.perRow[0]),
        delta(s.perRow[1]),
        solver{s.perRow[2], s.perRow[3], s.perRow[4],   s.perRow[5],
               s.perRow[6], s.perRow[7], s.particles[0]} {}

  int* const held;
  char* const isHeld;
  ConstraintRow* const rows;  ///< C_k = |d_k| - L_k, g = ±n_k, of the held springs
  Points best;                ///< the positions with the least excess so far
  double *const rhs, *const delta;
  RowScratch solver;
  int count = 0;  ///< springs held
  double leastExcess = std::numeric_limits<double>::infinity();
  long budget = 0, work = 0;  ///< rows times CG iterations: allowed, and done
  double previous = 0.0;      ///< the excess and the size of the set before the last correction
  int previousCount = 0;
  bool grew = false;  ///< the set grew at the last correction
};

// Gauss-Newton on C_k(x) = |d_k| - L_k = 0 for the springs k at or beyond their limit:
//   x ← x + W Jᵀ δ,  (J W Jᵀ + ε D) δ = -C,  J_k = (n_k at x_a, -n_k at x_b), n_k = d_k/|d_k|,
// the smallest correction in the mass norm, so that pinned ends (w = 0) never move and the
// momentum is kept. Before each correction the set takes in every spring beyond its limit; a
// spring once in it stays (held at its limit, as a taut thread: letting go of the springs a
// correction left short makes the set flicker and Newton stall). The projection and its CG are
// the ones of linalg/gauss_newton.h, preconditioned by D_k = w_a + w_b (|n_k| = 1; symmetric
// Gauss-Seidel halved the iterations but not the time). It stops when no
// spring is beyond its limit by more than kExactTolerance; if it cannot get there within
// kNewtonIterations corrections and kExactWork (a set no positions satisfy, or too large a cloth
// stretched too far in one step), it keeps the positions it found with the least excess, never
// worse than the sweeps'.
void StrainLimit::holdExactly(Points x, Stats& stats) const {
  const int m = size();
  Exact e(exactScratch(m, x.cols()), x.cols());
  std::fill(e.isHeld, e.isHeld + m, char(0));
  // The work allowed, in rows times CG iterations: kExactWork per limited spring.
  e.budget = long(kExactWork) * m;
  double excess = 0.0;
  const GaussNewtonResult held = gaussNewtonProject(
      x, e.rhs, e.delta,
      [&](Points y) {
        excess = holdBeyond(y, e);
        return linearize(y, e);
      },
      [&](int it) { return exactDone(x, e, excess, it); },
      [&](int it, double rr, double cc) { return enough(e, it, rr, cc, excess); });
  stats.newtonIterations += held.corrections;
  stats.linearIterations += held.linearIterations;
  stats.held = e.count;
  stats.excess = e.leastExcess;
}

double StrainLimit::holdBeyond(Points x, Exact& e) const {
  // The set, and the worst excess (|d| - L) / L over every spring.
  const int m = size();
  double excess = 0.0;
  e.count = 0;
  for (int s = 0; s < m; ++s) {
    const double len2 = (x.col(i_[s]) - x.col(j_[s])).squaredNorm();
    const bool beyond = !(len2 <= limit2_[s]);
    if (beyond) excess = std::max(excess, std::sqrt(len2) / limit_[s] - 1.0);
    e.isHeld[s] = e.isHeld[s] || beyond;
    if (e.isHeld[s]) e.held[e.count++] = s;
  }
  if (!std::isfinite(excess)) excess = std::numeric_limits<double>::infinity();
  return excess;
}

bool StrainLimit::exactDone(Points x, Exact& e, double excess, int it) const {
  if (excess < e.leastExcess) {
    e.leastExcess = excess;
    e.best = x;
  }
  // Outside Newton's basin it stops: an excess beyond kExactReach (where the sweeps are far
  // from converged, on a large cloth at a large step, a linearization is no guide and its
  // solve the dearest), or a correction that reduced it no further without taking in more
  // springs (while the set grows, the springs its corrections stretch raise the excess).
  e.grew = e.count > e.previousCount;
  const bool hopeless = excess > kExactReach || (it > 0 && excess >= e.previous && !e.grew);
  e.previous = excess;
  e.previousCount = e.count;
  if (excess <= kExactTolerance || hopeless || it == kNewtonIterations || e.work >= e.budget) {
    if (excess > e.leastExcess) x = e.best;
    return true;
  }
  return false;
}

RowSolver StrainLimit::linearize(Points x, Exact& e) const {
  for (int k = 0; k < e.count; ++k) {
    const int s = e.held[k];
    const Eigen::Vector3d d = x.col(i_[s]) - x.col(j_[s]);
    const double len = d.norm();
    ConstraintRow& row = e.rows[k];
    row.i = i_[s];
    row.j = j_[s];
    row.gi = d / len;
    row.gj = -row.gi;
    row.c = len - limit_[s];
  }
  return RowSolver(e.rows, e.count, w_.data(), kCompliance, e.solver);
}

bool StrainLimit::enough(Exact& e, int it, double rr, double cc, double excess) const {
  // The residual asked of CG, a share η of |C|: loose (0.1) while the set still grows, as the
  // next correction starts over with more springs; then η = excess for Newton's quadratic
  // convergence, but no tighter than the last correction needs (η excess <= tolerance). Each
  // iteration's work counts against the budget.
  const double eta = e.grew ? 0.1 : std::min(0.1, std::max(excess, 0.3 * kExactTolerance / excess));
  if (it > 0) e.work += e.count;
  return it >= 10 * e.count + 20 || e.work >= e.budget || rr <= eta * eta * cc;
}

double StrainLimit::maxStrain(ConstPoints x) const {
  double worst = 0.0;
  for (int s = 0; s < size(); ++s)
    worst = std::max(worst, ((x.col(i_[s]) - x.col(j_[s])).norm() - rest_[s]) / rest_[s]);
  return worst;
}

double StrainLimit::violation(ConstPoints x) const { return std::max(0.0, maxStrain(x) - p_.max); }

bool StrainLimit::distanceRows(std::vector<DistanceRow>& out) const {
  for (std::size_t k = 0; k < i_.size(); ++k)
    out.push_back({i_[k], j_[k], limit_[k], 0.0, 0.0, true});
  return true;
}

}  // namespace a3
