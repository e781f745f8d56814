#include "forces/springs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>

#include "a3/force_jacobian.h"
#include "parallel/kernel_clones.h"
#include "parallel/thread_scratch.h"
#include "system/divergence.h"

namespace a3 {

namespace {
// Below this length (relative to nothing: scenes are unit-sized) a spring has no direction.
constexpr double kTinyLength = 1e-12;

// Springs per chunk: the forces of one chunk (3 × 512 doubles) stay in the L1 cache between
// being computed and being summed onto the particles.
constexpr int kChunk = 512;
// Particles per band: a band's positions and forces stay in the cache while its springs are
// summed.
constexpr int kBand = 8192;

// The four forms of the spring kernel: with or without a damper, with parameters per spring or
// one set for a whole run (the cloth's runs all share theirs: two or three loads fewer per
// spring, the same arithmetic, the same bits).
enum class SpringForm { kEach, kShared, kDampedEach, kDampedShared };

// g_q = F_a = -k_q (|d| - r_q) d/|d| = -k_q (1 - r_q/|d|) d with d = x_a - x_b, for the `count`
// springs of one run (a = a0 + q, b = b0 + q); damped, g_q -= c_q ((w·d)/|d|²) d with
// w = v_a - v_b, i.e. F = -c ((v_a - v_b)·u) u with u = d/|d|. r/|d| (and the damping) is taken
// as 0 when |d| <= kTinyLength, computed for every lane, then selected, so that the loop
// vectorizes. Shared parameters are rest[0], k[0] and damping[0]; the velocities are read only
// by the damped forms.
template <SpringForm kForm>
A3_KERNEL_BODY void springSegmentBody(const double* __restrict ax, const double* __restrict ay,
                                      const double* __restrict az, const double* __restrict bx,
                                      const double* __restrict by, const double* __restrict bz,
                                      const double* __restrict avx, const double* __restrict avy,
                                      const double* __restrict avz, const double* __restrict bvx,
                                      const double* __restrict bvy, const double* __restrict bvz,
                                      const double* __restrict rest, const double* __restrict k,
                                      const double* __restrict damping, double* __restrict gx,
                                      double* __restrict gy, double* __restrict gz, int count) {
  constexpr bool kDamped = kForm == SpringForm::kDampedEach || kForm == SpringForm::kDampedShared;
  constexpr bool kShared = kForm == SpringForm::kShared || kForm == SpringForm::kDampedShared;
  // A run's shared parameters, read once (a load per spring would not be hoisted).
  double sharedRest = 0.0, sharedK = 0.0, sharedDamping = 0.0;
  if constexpr (kShared) {
    sharedRest = rest[0];
    sharedK = k[0];
    if constexpr (kDamped) sharedDamping = damping[0];
  }
  for (int q = 0; q < count; ++q) {
    const double rq = kShared ? sharedRest : rest[q];
    const double kq = kShared ? sharedK : k[q];
    const double dx = ax[q] - bx[q];
    const double dy = ay[q] - by[q];
    const double dz = az[q] - bz[q];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    double c;
    if constexpr (kDamped) {
      const double cq = kShared ? sharedDamping : damping[q];
      const double wd = (avx[q] - bvx[q]) * dx + (avy[q] - bvy[q]) * dy + (avz[q] - bvz[q]) * dz;
      const double inv = 1.0 / std::max(len, kTinyLength);
      const double restOverLen = len > kTinyLength ? rq * inv : 0.0;
      const double inv2 = len > kTinyLength ? inv * inv : 0.0;
      c = -kq * (1.0 - restOverLen) - cq * wd * inv2;
    } else {
      const double ratio = rq / std::max(len, kTinyLength);
      const double restOverLen = len > kTinyLength ? ratio : 0.0;
      c = -kq * (1.0 - restOverLen);
    }
    gx[q] = c * dx;
    gy[q] = c * dy;
    gz[q] = c * dz;
  }
}
A3_KERNEL_CLONES(springsEach, springSegmentBody<SpringForm::kEach>)
A3_KERNEL_CLONES(springsShared, springSegmentBody<SpringForm::kShared>)
A3_KERNEL_CLONES(dampedSpringsEach, springSegmentBody<SpringForm::kDampedEach>)
A3_KERNEL_CLONES(dampedSpringsShared, springSegmentBody<SpringForm::kDampedShared>)

// f_q += sign g_q for q in [0, count): sign = +1 on the a-ends of a run, -1 on the b-ends.
template <bool kAdd>
A3_KERNEL_BODY void sumSegmentBody(double* __restrict fx, double* __restrict fy,
                                   double* __restrict fz, const double* __restrict gx,
                                   const double* __restrict gy, const double* __restrict gz,
                                   int count) {
  for (int q = 0; q < count; ++q) {
    fx[q] = kAdd ? fx[q] + gx[q] : fx[q] - gx[q];
    fy[q] = kAdd ? fy[q] + gy[q] : fy[q] - gy[q];
    fz[q] = kAdd ? fz[q] + gz[q] : fz[q] - gz[q];
  }
}
A3_KERNEL_CLONES(addSegment, sumSegmentBody<true>)
A3_KERNEL_CLONES(subtractSegment, sumSegmentBody<false>)

// f_q = (f_q + ga_q) - gb_q for q in [0, count), or (f_q - gb_q) + ga_q if kBFirst: particles
// that are the a-end of one spring of a chunk and the b-end of another take both sums in one
// pass, in the order the two passes above give them (the same bits, one load and store of f
// fewer).
template <bool kBFirst>
A3_KERNEL_BODY void addAndSubtractSegmentBody(double* __restrict fx, double* __restrict fy,
                                              double* __restrict fz, const double* __restrict ax,
                                              const double* __restrict ay,
                                              const double* __restrict az,
                                              const double* __restrict bx,
                                              const double* __restrict by,
                                              const double* __restrict bz, int count) {
  for (int q = 0; q < count; ++q) {
    fx[q] = kBFirst ? (fx[q] - bx[q]) + ax[q] : (fx[q] + ax[q]) - bx[q];
    fy[q] = kBFirst ? (fy[q] - by[q]) + ay[q] : (fy[q] + ay[q]) - by[q];
    fz[q] = kBFirst ? (fz[q] - bz[q]) + az[q] : (fz[q] + az[q]) - bz[q];
  }
}
A3_KERNEL_CLONES(addThenSubtractSegment, addAndSubtractSegmentBody<false>)
A3_KERNEL_CLONES(subtractThenAddSegment, addAndSubtractSegmentBody<true>)

// s_p = x_p for p in [0, count): the particles' coordinates from one column per particle
// (x, y, z interleaved) to one array per coordinate.
A3_KERNEL_BODY void deinterleaveBody(const double* __restrict x, double* __restrict sx,
                                     double* __restrict sy, double* __restrict sz, int count) {
  for (int p = 0; p < count; ++p) {
    sx[p] = x[3 * p];
    sy[p] = x[3 * p + 1];
    sz[p] = x[3 * p + 2];
  }
}
A3_KERNEL_CLONES(deinterleave, deinterleaveBody)

// f_p += F_p for p in [0, count): the forces from one array per coordinate onto the columns.
A3_KERNEL_BODY void addInterleavedBody(double* __restrict f, const double* __restrict fx,
                                       const double* __restrict fy, const double* __restrict fz,
                                       int count) {
  for (int p = 0; p < count; ++p) {
    f[3 * p] += fx[p];
    f[3 * p + 1] += fy[p];
    f[3 * p + 2] += fz[p];
  }
}
A3_KERNEL_CLONES(addInterleaved, addInterleavedBody)

// The tags of Springs' two sets of thread scratch (thread_scratch.h): positions and forces
// (sx, sy, sz, fx, fy, fz), and velocities (svx, svy, svz; only when some spring is damped).
struct PositionsAndForces;
struct Velocities;

// Raw views of the plan and one thread's scratch, shared by the stages of one range's
// evaluation: positions of particles [xBegin, …) at sx[p - xBegin], forces of particles
// [fBegin, …) at fx[p - fBegin].
struct Work {
  const SpringRun* runs;
  int runCount;
  const double* rest;
  const double* k;
  const double* damping;  ///< per plan spring, or null when no spring is damped
  const double *sx, *sy, *sz;
  const double *svx, *svy, *svz;  ///< velocities beside sx, sy, sz (only when damped)
  int xBegin;
  double *fx, *fy, *fz;
  int fBegin;

  // g of plan springs [s, s + count) of run `run`, into (gx, gy, gz)[0, count).
  void forces(const SpringRun& run, int s, int count, double* ox, double* oy, double* oz) const {
    const int a = run.first + (s - run.spring) - xBegin, b = a + run.offset;
    const int p = run.uniform ? run.spring : s;  // the run's shared parameters, or their own
    const bool damped = damping != nullptr;
    const double* none = nullptr;
    const double *avx = damped ? svx + a : none, *avy = damped ? svy + a : none;
    const double *avz = damped ? svz + a : none, *bvx = damped ? svx + b : none;
    const double *bvy = damped ? svy + b : none, *bvz = damped ? svz + b : none;
    auto call = [&](auto kernel) {
      kernel(sx + a, sy + a, sz + a, sx + b, sy + b, sz + b, avx, avy, avz, bvx, bvy, bvz, rest + p,
             k + p, damped ? damping + p : none, ox, oy, oz, count);
    };
    if (damped && run.uniform)
      call([](auto... x) { dampedSpringsShared(x...); });
    else if (damped)
      call([](auto... x) { dampedSpringsEach(x...); });
    else if (run.uniform)
      call([](auto... x) { springsShared(x...); });
    else
      call([](auto... x) { springsEach(x...); });
  }
  // Sums the chunk [s, s + count) of run `run` (forces at ox, oy, oz) onto the particles in
  // [p0, p1): +g on a-ends, then -g on b-ends (the other way round if run.bEndsFirst). A
  // particle that is both an a-end and a b-end of the chunk takes both in one pass.
  void sum(const SpringRun& run, int s, int count, const double* ox, const double* oy,
           const double* oz, int p0, int p1) const {
    const int a = run.first + (s - run.spring);
    const int aLo = std::max(p0, a), aHi = std::min(p1, a + count);
    const int b = a + run.offset;
    const int bLo = std::max(p0, b), bHi = std::min(p1, b + count);
    // Both ends: [lo, hi) (empty if the two ranges do not meet). One end only: the parts of
    // each range before lo and from hi (the whole range if the two do not meet).
    const int lo = std::max(aLo, bLo), hi = std::min(aHi, bHi);
    addEnds(a, aLo, std::min(aHi, lo), ox, oy, oz);
    addEnds(a, std::max(aLo, hi), aHi, ox, oy, oz);
    subtractEnds(b, bLo, std::min(bHi, lo), ox, oy, oz);
    subtractEnds(b, std::max(bLo, hi), bHi, ox, oy, oz);
    if (lo >= hi) return;
    double *px = fx + (lo - fBegin), *py = fy + (lo - fBegin), *pz = fz + (lo - fBegin);
    const double *ax = ox + (lo - a), *ay = oy + (lo - a), *az = oz + (lo - a);
    const double *bx = ox + (lo - b), *by = oy + (lo - b), *bz = oz + (lo - b);
    if (run.bEndsFirst)
      subtractThenAddSegment(px, py, pz, ax, ay, az, bx, by, bz, hi - lo);
    else
      addThenSubtractSegment(px, py, pz, ax, ay, az, bx, by, bz, hi - lo);
  }
  // f_p += g of the a-ends p in [lo, hi) of a chunk whose first a-end is a; f_p -= g likewise.
  void addEnds(int a, int lo, int hi, const double* ox, const double* oy, const double* oz) const {
    if (lo < hi)
      addSegment(fx + (lo - fBegin), fy + (lo - fBegin), fz + (lo - fBegin), ox + (lo - a),
                 oy + (lo - a), oz + (lo - a), hi - lo);
  }
  void subtractEnds(int b, int lo, int hi, const double* ox, const double* oy,
                    const double* oz) const {
    if (lo < hi)
      subtractSegment(fx + (lo - fBegin), fy + (lo - fBegin), fz + (lo - fBegin), ox + (lo - b),
                      oy + (lo - b), oz + (lo - b), hi - lo);
  }
};

// Runs are visited in plan order, each in chunks of kChunk springs, and a chunk's a-ends are
// summed before its b-ends. The forces on the particles [p0, p1) come from the springs of
// every chunk with an end among them (only the stretch of the chunk from the first such
// spring to the last is computed: its ends lie within a spring's reach of [p0, p1)), summed
// onto those particles only, in that same order: the forces are the same, bit for bit,
// however the particles are cut into ranges (bands, threads).
void rangeForces(const Work& w, int p0, int p1) {
  alignas(64) double bx[kChunk], by[kChunk], bz[kChunk];
  for (int r = 0; r < w.runCount; ++r) {
    const SpringRun& run = w.runs[r];
    const int end = run.spring + run.length;
    for (int s = run.spring; s < end; s += kChunk) {
      const int count = std::min(kChunk, end - s);
      const int a = run.first + (s - run.spring), b = a + run.offset;
      // Springs q of the chunk with a + q or b + q in [p0, p1), and those between them.
      const int lo = std::max(0, std::min(p0 - a, p0 - b));
      const int hi = std::min(count, std::max(p1 - a, p1 - b));
      if (lo >= hi) continue;
      w.forces(run, s + lo, hi - lo, bx + lo, by + lo, bz + lo);
      w.sum(run, s, count, bx, by, bz, p0, p1);
    }
  }
}
}  // namespace

int Springs::add(int i, int j, double restLength, double stiffness, SpringKind kind,
                 double damping) {
  i_.push_back(i);
  j_.push_back(j);
  rest_.push_back(restLength);
  k_.push_back(stiffness);
  c_.push_back(damping);
  kind_.push_back(kind);
  damped_ = damped_ || damping != 0;
  planned_.store(false, std::memory_order_relaxed);  // no evaluation runs meanwhile
  return size() - 1;
}

int Springs::count(SpringKind kind) const {
  return static_cast<int>(std::count(kind_.begin(), kind_.end(), kind));
}

void Springs::ensurePlanned() const {
  if (planned_.load(std::memory_order_acquire)) return;
  const std::lock_guard<std::mutex> lock(planLock_);
  if (planned_.load(std::memory_order_relaxed)) return;
  plan();
  planned_.store(true, std::memory_order_release);
}

// Springs sorted by (offset, first particle, spring index): a total order, so the plan is
// unique.
std::vector<int> Springs::planOrder() const {
  std::vector<int> order(size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [this](int s, int t) {
    const int os = j_[s] - i_[s], ot = j_[t] - i_[t];
    if (os != ot) return os < ot;
    if (i_[s] != i_[t]) return i_[s] < i_[t];
    return s < t;
  });
  return order;
}

// The runs of consecutive springs of one offset in `order` (spring: their first place in it),
// each uniform if its springs share rest length, stiffness and damping.
std::vector<SpringRun> Springs::runsOf(const std::vector<int>& order) const {
  std::vector<Run> runs;
  for (int q = 0; q < size(); ++q) {
    const int s = order[q];
    const int offset = j_[s] - i_[s];
    if (!runs.empty() && runs.back().offset == offset &&
        runs.back().first + runs.back().length == i_[s])
      ++runs.back().length;
    else
      runs.push_back({q, 1, i_[s], offset, true, false});
  }
  for (Run& run : runs)
    for (int q = run.spring + 1; q < run.spring + run.length && run.uniform; ++q) {
      const int s = order[q], s0 = order[run.spring];
      run.uniform = rest_[s] == rest_[s0] && k_[s] == k_[s0] && c_[s] == c_[s0];
    }
  return runs;
}

namespace {
// The runs of the plan, joined: `joined` gets them, the result the spring of each slot (-1 for
// an idle one).
//
// Joining runs R_1 … R_m of one offset o (each within one chunk, the whole within one chunk)
// into one run keeps every particle's order of sums. A particle p is the a-end of spring p
// and the b-end of spring p - o. Apart, the a-end comes first when both springs are in one
// run (one chunk); when they are in two runs, the earlier run's end comes first: the b-end if
// o > 0 (spring p - o is the earlier), the a-end if o <= 0. Joined, one order holds for the
// whole run, so for o > 0 either every such pair lies within one R_k (a-ends first: every
// gap between the R_k is at least o slots) or none does (b-ends first: every R_k is at most o
// long). The idle slots add exactly ±0 to accumulators that start at +0 and so are never -0:
// no bit changes.
std::vector<int> joinRuns(const std::vector<SpringRun>& runs, const std::vector<int>& order,
                          std::vector<SpringRun>& joined) {
  joined.clear();
  std::vector<int> slotSpring;  // the spring of each slot, -1 for an idle one
  bool gapsAtLeastOffset = true, lengthsAtMostOffset = true;
  int idle = 0;
  for (const SpringRun& r : runs) {
    if (!joined.empty()) {
      SpringRun& last = joined.back();
      const int gap = r.first - (last.first + last.length);
      const int o = r.offset;
      const bool gapsStay = gapsAtLeastOffset && (o <= 0 || gap >= o);
      const bool lengthsStay = lengthsAtMostOffset && r.length <= o;
      // Joined only if at most a fifth of the slots would be idle.
      const bool join = last.offset == o && gap >= 0 && r.first + r.length - last.first <= kChunk &&
                        5 * (idle + gap) <= last.length + gap + r.length &&
                        (gapsStay || lengthsStay);
      if (join) {
        slotSpring.insert(slotSpring.end(), gap, -1);
        for (int q = r.spring; q < r.spring + r.length; ++q) slotSpring.push_back(order[q]);
        last.length += gap + r.length;
        last.uniform = false;
        last.bEndsFirst = !gapsStay;
        gapsAtLeastOffset = gapsStay;
        lengthsAtMostOffset = lengthsStay;
        idle += gap;
        continue;
      }
    }
    joined.push_back(
        {static_cast<int>(slotSpring.size()), r.length, r.first, r.offset, r.uniform, false});
    for (int q = r.spring; q < r.spring + r.length; ++q) slotSpring.push_back(order[q]);
    gapsAtLeastOffset = true;
    lengthsAtMostOffset = r.length <= r.offset;
    idle = 0;
  }
  return slotSpring;
}
}  // namespace

// planRest_, planK_ and planC_ per slot of the plan from its spring (0 for an idle slot).
// A joined run is not uniform: its slots keep their own rest length, stiffness and damping
// (0 for the idle ones).
void Springs::fillSlots(const std::vector<int>& slotSpring) const {
  const std::size_t slots = slotSpring.size();
  planRest_.assign(slots, 0.0);
  planK_.assign(slots, 0.0);
  planC_.assign(damped_ ? slots : 0, 0.0);
  for (std::size_t q = 0; q < slots; ++q) {
    const int s = slotSpring[q];
    if (s < 0) continue;
    planRest_[q] = rest_[s];
    planK_[q] = k_[s];
    if (damped_) planC_[q] = c_[s];
  }
}

void Springs::plan() const {
  const std::vector<int> order = planOrder();
  const std::vector<Run> runs = runsOf(order);
  reach_ = 0;
  for (const Run& run : runs) reach_ = std::max(reach_, std::abs(run.offset));
  fillSlots(joinRuns(runs, order, runs_));
}

void Springs::addForces(ConstPoints x, ConstPoints v, double t, Points f) const {
  addRangeForces(x, v, t, f, 0, static_cast<int>(x.cols()));
}

void Springs::addRangeForces(ConstPoints x, ConstPoints v, double, Points f, int begin,
                             int end) const {
  if (begin >= end) return;
  ensurePlanned();
  const int n = static_cast<int>(x.cols());
  // The thread's scratch, sized for every particle (whatever the range: a range that moves or
  // grows from one evaluation to the next needs no new memory).
  const auto [sx, sy, sz, fx, fy, fz] = threadScratch<PositionsAndForces, 6>(n);
  // The positions of [xBegin, xEnd): the range and the particles within reach of it, to
  // structure-of-arrays.
  const int xBegin = std::max(0, begin - reach_), xEnd = std::min(n, end + reach_);
  deinterleave(x.data() + 3 * long(xBegin), sx, sy, sz, xEnd - xBegin);
  double *svx = nullptr, *svy = nullptr, *svz = nullptr;
  if (damped_) {
    const std::array<double*, 3> sv = threadScratch<Velocities, 3>(n);
    svx = sv[0], svy = sv[1], svz = sv[2];
    deinterleave(v.data() + 3 * long(xBegin), svx, svy, svz, xEnd - xBegin);
  }
  const Work w{runs_.data(),
               static_cast<int>(runs_.size()),
               planRest_.data(),
               planK_.data(),
               damped_ ? planC_.data() : nullptr,
               sx,
               sy,
               sz,
               svx,
               svy,
               svz,
               xBegin,
               fx,
               fy,
               fz,
               begin};
  // F = the springs' forces on [begin, end), band by band (the same bits as one range: see
  // rangeForces).
  const int count = end - begin;
  std::fill(w.fx, w.fx + count, 0.0);
  std::fill(w.fy, w.fy + count, 0.0);
  std::fill(w.fz, w.fz + count, 0.0);
  for (int p0 = begin; p0 < end; p0 += kBand) rangeForces(w, p0, std::min(end, p0 + kBand));
  // f += F
  addInterleaved(f.data() + 3 * long(begin), w.fx, w.fy, w.fz, count);
}

std::optional<std::string> Springs::findDivergence(ConstPoints x) const {
  // Counts the springs with |d|² > (kTornStretch r)² (a branch-free loop); only when there is
  // one does it look for the worst and say so. A spring of rest length 0 is never torn.
  const int m = size();
  const double* px = x.data();
  const double bound2 = kTornStretch * kTornStretch;
  int torn = 0;
  for (int s = 0; s < m; ++s) {
    const double* a = px + 3 * i_[s];
    const double* b = px + 3 * j_[s];
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    torn += dx * dx + dy * dy + dz * dz > bound2 * rest_[s] * rest_[s] && rest_[s] > 0;
  }
  if (torn == 0) return std::nullopt;
  int worst = 0;
  double worstRatio = 0.0;
  for (int s = 0; s < m; ++s) {
    if (!(rest_[s] > 0)) continue;
    const double ratio = (x.col(i_[s]) - x.col(j_[s])).norm() / rest_[s];
    if (ratio > worstRatio) worst = s, worstRatio = ratio;
  }
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "%d spring(s) torn beyond %g times their rest length (the worst, between "
                "particles %d and %d, at %.3g times)",
                torn, kTornStretch, i_[worst], j_[worst], worstRatio);
  return std::string(buf);
}

double Springs::potentialEnergy(ConstPoints x, double) const {
  double u = 0.0;
  for (int s = 0; s < size(); ++s) {
    const double stretch = (x.col(i_[s]) - x.col(j_[s])).norm() - rest_[s];
    u += 0.5 * k_[s] * stretch * stretch;
  }
  return u;
}

// ∂F_i/∂x_i for F_i = -k (1 - r/l) d, l = |d|, u = d/l:
//   K = -k [u uᵀ + (1 - r/l) (I - u uᵀ)].
// Along the spring the stiffness is k > 0; across it, (1 - r/l) is negative when the spring is
// compressed (l < r), which makes K indefinite and the implicit system matrix M - h² ∂F/∂x
// possibly indefinite, so conjugate gradients could fail. We clamp the transverse factor to
// max(0, 1 - r/l) (rather than dropping the transverse term altogether): stretched springs keep
// their exact Jacobian, compressed ones lose only the part that would make -K indefinite, and
// -K stays positive semidefinite. A spring shorter than kTinyLength has no direction; there the
// force is -k d, whose Jacobian -k I we use.
//
// The damper F_i = -c (u uᵀ)(v_i - v_j) gives ∂F_i/∂v_i = ∂F_j/∂v_j = -c u uᵀ and
// ∂F_i/∂v_j = ∂F_j/∂v_i = +c u uᵀ (negative semidefinite: M - h ∂F/∂v stays positive definite).
// Its ∂F/∂x (u turning) is left out, as Baraff and Witkin do: it is not symmetric and small
// next to the stiffness.
void Springs::addJacobians(ConstPoints x, ConstPoints, double, ForceJacobian& J) const {
  const int m = size();
  if (J.recording()) {
    for (int s = 0; s < m; ++s) {
      J.addPairDx(first(s), second(s), Eigen::Matrix3d::Zero());
      if (c_[s] != 0) J.addPairDv(first(s), second(s), Eigen::Matrix3d::Zero());
    }
    return;
  }
  Eigen::Matrix3d K, D;
  for (int s = 0; s < m; ++s) {
    const int a = first(s), b = second(s);
    pairJacobians(s, x, K, D);
    if (c_[s] != 0) J.addPairDv(a, b, D);
    J.addPairDx(a, b, K);
  }
}

void Springs::addRangeJacobians(ConstPoints x, ConstPoints, double, ForceJacobian& J, int begin,
                                int end) const {
  const int m = size();
  Eigen::Matrix3d K, D;
  for (int s = 0; s < m; ++s) {
    const int a = first(s), b = second(s);
    if ((a < begin || a >= end) && (b < begin || b >= end)) continue;
    pairJacobians(s, x, K, D);
    J.addPairInRows(a, b, K, c_[s] != 0 ? &D : nullptr, begin, end);
  }
}

// Spring s's ∂F_a/∂x_a = -k [u uᵀ + max(0, 1 - r/|d|) (I - u uᵀ)] and its damper's
// ∂F_a/∂v_a = -c u uᵀ, d = x_a - x_b, u = d/|d|; -k I and 0 for a spring of (near) zero length.
void Springs::pairJacobians(int s, ConstPoints x, Eigen::Matrix3d& K, Eigen::Matrix3d& D) const {
  const Eigen::Vector3d d = x.col(first(s)) - x.col(second(s));
  const double len = d.norm();
  if (len > kTinyLength) {
    const Eigen::Vector3d u = d / len;
    const double transverse = std::max(0.0, 1.0 - restLength(s) / len);
    const Eigen::Matrix3d uu = u * u.transpose();
    K = -stiffness(s) * (uu + transverse * (Eigen::Matrix3d::Identity() - uu));
    D = -c_[s] * uu;
  } else {
    K = -stiffness(s) * Eigen::Matrix3d::Identity();
    D.setZero();
  }
}

bool Springs::distanceRows(std::vector<DistanceRow>& out) const {
  for (int s = 0; s < size(); ++s)
    if (k_[s] == 0.0 && c_[s] != 0.0) return false;
  for (int s = 0; s < size(); ++s)
    if (k_[s] != 0.0) out.push_back({i_[s], j_[s], rest_[s], 1.0 / k_[s], c_[s], false});
  return true;
}

}  // namespace a3
