#include "a3/strain_limit.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "a3/springs.h"
#include "thread_scratch.h"

namespace a3 {

namespace {
// The tags of the projection's two sets of thread scratch (thread_scratch.h): the positions
// at the start and a sweep's summed corrections (3n each), and their summed weights (n).
struct StartAndDelta;
struct Count;
}  // namespace

StrainLimit::StrainLimit(const Springs& springs, const Eigen::VectorXd& inverseMasses,
                         const StrainLimitParams& p)
    : p_(p) {
  for (int s = 0; s < springs.size(); ++s) {
    const SpringKind kind = springs.kind(s);
    if (kind != SpringKind::kStructural && !(p.shear && kind == SpringKind::kShear)) continue;
    const int a = springs.first(s), b = springs.second(s);
    const double wa = inverseMasses[a], wb = inverseMasses[b];
    if (wa + wb == 0) continue;  // both ends pinned: nothing can move
    // A spring of rest length 0 has no strain to limit ((|d| - r) / r is undefined); every
    // length would be beyond its limit of 0, and the sweeps would never end early.
    if (!(springs.restLength(s) > 0)) continue;
    i_.push_back(a);
    j_.push_back(b);
    rest_.push_back(springs.restLength(s));
    limit_.push_back((1.0 + p.max) * springs.restLength(s));
    limit2_.push_back(limit_.back() * limit_.back());
    wi_.push_back(wa / (wa + wb));
    wj_.push_back(wb / (wa + wb));
  }
}

void StrainLimit::project(Points x, Points v, ConstPoints, double, double h) const {
  const int m = size();
  const Eigen::Index n = x.cols();
  // x at the start, for the velocity correction (after a step); a sweep's Σ |p_k| p_k and Σ |p_k|
  // of the corrections p_k proposed to each particle: the thread's scratch.
  const auto [startData, deltaData] = threadScratch<StartAndDelta, 2>(3 * n);
  Points start(startData, 3, n), delta(deltaData, 3, n);
  Eigen::Map<Eigen::VectorXd> count(threadScratch<Count, 1>(n)[0], n);
  if (h > 0) start = x;
  // The springs beyond their limit in this sweep: the calling thread's own list.
  thread_local std::vector<int> beyondLimit;
  if (static_cast<int>(beyondLimit.size()) < m) beyondLimit.resize(m);
  int* over = beyondLimit.data();
  // Jacobi sweeps: every spring beyond its limit proposes to move its ends (w_a/(w_a+w_b) and
  // w_b/(w_a+w_b) of its excess), all from the same positions, and each particle moves by
  // the mean of its proposals p_k weighted by their lengths, Σ |p_k| p_k / Σ |p_k| (over-relaxing
  // it, as Macklin et al. 2014 do, fed oscillations back through the velocity correction).
  // The order of the springs does not matter, so a mirror-symmetric cloth stays symmetric (a
  // Gauss-Seidel sweep would not), and the weights make the move a continuous function of the
  // positions: a spring that just reaches its limit proposes nothing and weighs nothing (a plain
  // mean would jump when a proposal appears).
  for (int sweep = 0; sweep < p_.iterations; ++sweep) {
    // First the springs beyond their limit, |d|² > L², in a branch-free pass (most are not):
    // a sweep that finds none changes nothing and ends the projection.
    int overCount = 0;
    for (int s = 0; s < m; ++s) {
      over[overCount] = s;
      overCount += !((x.col(i_[s]) - x.col(j_[s])).squaredNorm() <= limit2_[s]);
    }
    if (overCount == 0) break;
    delta.setZero();
    count.setZero();
    bool beyond = false;
    for (int k = 0; k < overCount; ++k) {
      const int s = over[k];
      const int a = i_[s], b = j_[s];
      const Eigen::Vector3d d = x.col(a) - x.col(b);
      const double len = std::sqrt(d.squaredNorm());
      // x_a -= w_a/(w_a+w_b) (|d| - L) d/|d|, x_b += w_b/(w_a+w_b) (|d| - L) d/|d|: |d| = L.
      const Eigen::Vector3d excess = (len - limit_[s]) / len * d;
      const double e = excess.norm();
      const double pa = wi_[s] * e, pb = wj_[s] * e;
      delta.col(a) -= pa * wi_[s] * excess;
      delta.col(b) += pb * wj_[s] * excess;
      count[a] += pa;
      count[b] += pb;
      beyond = beyond || len > (1.0 + p_.tolerance) * limit_[s];
    }
    for (Eigen::Index i = 0; i < n; ++i)
      if (count[i] > 0) x.col(i) += delta.col(i) / count[i];
    if (!beyond) break;
  }
  // The velocities the corrected positions imply: v += Δx / h (Provot's inverse dynamics), so
  // that the velocity which carried a particle beyond the limit does not carry it there again.
  if (h > 0) v += (x - start) / h;
}

double StrainLimit::maxStrain(ConstPoints x) const {
  double worst = 0.0;
  for (int s = 0; s < size(); ++s)
    worst = std::max(worst, ((x.col(i_[s]) - x.col(j_[s])).norm() - rest_[s]) / rest_[s]);
  return worst;
}

double StrainLimit::violation(ConstPoints x) const { return std::max(0.0, maxStrain(x) - p_.max); }

}  // namespace a3
