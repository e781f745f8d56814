#include "steppers/implicit_euler.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "a3/mechanical_system.h"
#include "constraints/rigid_constraints.h"
#include "linalg/conjugate_gradients.h"
#include "parallel/kernel_clones.h"
#include "parallel/parallel_for.h"

namespace a3 {

namespace {
// The conjugate-gradient kernels fuse the vector passes of an iteration (four instead of seven).
// Their sums run in eight lanes, lane l over the entries i ≡ l (mod 8), added up in a fixed
// order at the end: the same bits whatever vector width the kernel is compiled for.
constexpr int kLanes = 8;

double addLanes(const double* lane) {
  return ((lane[0] + lane[1]) + (lane[2] + lane[3])) + ((lane[4] + lane[5]) + (lane[6] + lane[7]));
}

// a·b over m entries.
A3_KERNEL_BODY double dotBody(const double* __restrict a, const double* __restrict b, int m) {
  double lane[kLanes] = {};
  int i = 0;
  for (; i + kLanes <= m; i += kLanes)
    for (int l = 0; l < kLanes; ++l) lane[l] += a[i + l] * b[i + l];
  for (int l = 0; i < m; ++i, ++l) lane[l] += a[i] * b[i];
  return addLanes(lane);
}
A3_KERNEL_CLONES(dot, dotBody)

// dv += α p, r -= α q; returns r·r.
A3_KERNEL_BODY double stepSolutionBody(double alpha, const double* __restrict p,
                                       const double* __restrict q, double* __restrict dv,
                                       double* __restrict r, int m) {
  double lane[kLanes] = {};
  int i = 0;
  for (; i + kLanes <= m; i += kLanes)
    for (int l = 0; l < kLanes; ++l) {
      dv[i + l] += alpha * p[i + l];
      r[i + l] -= alpha * q[i + l];
      lane[l] += r[i + l] * r[i + l];
    }
  for (int l = 0; i < m; ++i, ++l) {
    dv[i] += alpha * p[i];
    r[i] -= alpha * q[i];
    lane[l] += r[i] * r[i];
  }
  return addLanes(lane);
}
A3_KERNEL_CLONES(stepSolution, stepSolutionBody)

// p = s + β p.
A3_KERNEL_BODY void stepDirectionBody(double beta, const double* __restrict s, double* __restrict p,
                                      int m) {
  for (int i = 0; i < m; ++i) p[i] = s[i] + beta * p[i];
}
A3_KERNEL_CLONES(stepDirection, stepDirectionBody)

// s_i = P_i⁻¹ r_i for particles i in [begin, end), with P_i⁻¹ the inverse of A's diagonal
// block i, entry (a, c) at P[(3a + c) n + i]; vectors component-major. Returns their r·s.
A3_KERNEL_BODY double preconditionBody(const double* __restrict P, const double* __restrict r,
                                       double* __restrict s, int n, int begin, int end) {
  const double *rx = r, *ry = r + n, *rz = r + 2 * n;
  double *sx = s, *sy = s + n, *sz = s + 2 * n;
  double lane[kLanes] = {};
  auto particle = [&](int i) {
    sx[i] = P[i] * rx[i] + P[n + i] * ry[i] + P[2 * n + i] * rz[i];
    sy[i] = P[3 * n + i] * rx[i] + P[4 * n + i] * ry[i] + P[5 * n + i] * rz[i];
    sz[i] = P[6 * n + i] * rx[i] + P[7 * n + i] * ry[i] + P[8 * n + i] * rz[i];
    return rx[i] * sx[i] + ry[i] * sy[i] + rz[i] * sz[i];
  };
  int i = begin;
  for (; i + kLanes <= end; i += kLanes)
    for (int l = 0; l < kLanes; ++l) lane[l] += particle(i + l);
  for (int l = 0; i < end; ++i, ++l) lane[l] += particle(i);
  return addLanes(lane);
}
A3_KERNEL_CLONES(precondition, preconditionBody)

// CG's sums are taken per block of kSumBlock particles (its three components' slices, each in
// lanes, added x + y + z) and the blocks' sums added in block order; a thread takes whole
// blocks, so the sums are the same bits on any number of threads.
constexpr int kSumBlock = 512;

struct Block {
  int begin, count;  // particles [begin, begin + count)
};
Block blockOf(int k, int n) {
  const int begin = k * kSumBlock;
  return {begin, std::min(kSumBlock, n - begin)};
}

// Σ over the slices of block k of f(offset, count), offset the slice's first entry: x + y + z.
template <class Slice>
double sumOverSlices(Block b, int n, Slice&& f) {
  return (f(b.begin, b.count) + f(n + b.begin, b.count)) + f(2 * n + b.begin, b.count);
}

// The blocks' sums, added in block order.
double sumInOrder(const std::vector<double>& part) {
  double sum = 0.0;
  for (const double s : part) sum += s;
  return sum;
}

// Runs phase(kb, ke) on the blocks [kb, ke) of n particles, split over the threads
// (parallel_for.h) when there are enough of them.
template <class Phase>
void forBlocks(int n, Phase& phase) {
  const int blocks = (n + kSumBlock - 1) / kSumBlock;
  parallelFor(blocks, grainFor(blocks, (kMinParticlesPerBlock + kSumBlock - 1) / kSumBlock), phase);
}
}  // namespace

void ImplicitEuler::rebuildPattern(const MechanicalSystem& ms) {
  const int n = ms.particleCount();
  const State& X = ms.state();
  J_.beginPattern(n, JacobianForm::kCombined);
  ms.addForceJacobians(positions(X), velocities(X), ms.time(), J_);
  J_.endPattern();
  A_.setPattern(J_);

  pinned_.assign(n, 0);
  for (const Pin& p : ms.pins()) pinned_[p.particle] = 1;

  F_.resize(3, n);
  z_.resize(3, n);
  moved_.resize(3, n);
  for (Eigen::VectorXd* v : {&b_, &r_, &p_, &q_, &s_}) v->resize(3 * n);
  multigridBuilt_ = false;
  const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
  for (std::vector<double>* part : {&pqPart_, &rrPart_, &rsPart_}) part->assign(blocks, 0.0);
  blockInverse_.setZero(9 * n);
  dv_.setZero(3 * n);
  for (int k = 0; k < kHistory; ++k) {
    last_[k].setZero(3 * n);
    lastA_[k].setZero(3 * n);
  }
  history_ = 0;  // the first step starts from Δv = 0
  seenSystem_ = ms.id();
  seenVersion_ = ms.structureVersion();
  seenParticles_ = n;
}

void ImplicitEuler::multiply(const double* p, double* q) {
  const int n = A_.blockRows();
  auto rows = [&](int kb, int ke) {
    A_.multiply(p, q, blockOf(kb, n).begin, blockOf(ke - 1, n).begin + blockOf(ke - 1, n).count);
  };
  forBlocks(n, rows);
}

// A's row i: A_ii = M_i - [h ∂F/∂v + h² ∂F/∂x]_ii (the identity if i is pinned) and its inverse,
// the blocks (i, j > i) (zero if i or j is pinned), and b_i = h (F_i + h (∂F/∂x v)_i) - moved_i
// (z_i if i is pinned). Every write is row i's own.
void ImplicitEuler::fillRows(int begin, int end, const Eigen::VectorXd& m, double h) {
  const int n = A_.blockRows();
  for (int i = begin; i < end; ++i) {
    for (int k = J_.rowBegin(i); k < J_.rowEnd(i); ++k) {
      const int j = J_.column(k);
      if (j < i) continue;  // below the diagonal: the transpose of block (j, i)
      Eigen::Matrix3d Ak = J_.sum(k);
      if (i == j) {
        Ak.diagonal().array() += m[i];
        if (pinned_[i]) Ak.setIdentity();
        A_.setDiagonal(i, Ak);
        const Eigen::Matrix3d P = blockInverse(Ak);
        for (int e = 0; e < 9; ++e) blockInverse_[e * n + i] = P(e / 3, e % 3);
        continue;
      }
      if (pinned_[i] || pinned_[j]) Ak.setZero();
      A_.setUpper(A_.upperSlot(k), Ak);
    }
    const Eigen::Vector3d bi =
        pinned_[i] ? Eigen::Vector3d(z_.col(i))
                   : Eigen::Vector3d(h * (F_.col(i) + h * J_.dxTimesV().col(i)) - moved_.col(i));
    for (int a = 0; a < 3; ++a) b_[a * n + i] = bi[a];
  }
}

// Per block k of [kb, ke): s = B r and r·s (block Jacobi; the multigrid cycle runs after), and
// r·r, after (when updating) Δv += α p, r -= α q.
void ImplicitEuler::updateBlocks(int kb, int ke, double alpha, bool updating) {
  const int n = A_.blockRows();
  double *dv = dv_.data(), *r = r_.data(), *p = p_.data(), *q = q_.data(), *s = s_.data();
  const double* P = blockInverse_.data();
  const bool multigrid = preconditioner_ == Preconditioner::kMultigrid;
  for (int k = kb; k < ke; ++k) {
    const Block b = blockOf(k, n);
    if (updating)
      rrPart_[k] = sumOverSlices(
          b, n, [&](int o, int c) { return stepSolution(alpha, p + o, q + o, dv + o, r + o, c); });
    else
      rrPart_[k] = sumOverSlices(b, n, [&](int o, int c) { return dot(r + o, r + o, c); });
    if (!multigrid) rsPart_[k] = a3::precondition(P, r, s, n, b.begin, b.begin + b.count);
  }
}

// Per block k of [kb, ke): r·s, s = B r from the multigrid cycle.
void ImplicitEuler::residualDotsAfterCycle(int kb, int ke) {
  const int n = A_.blockRows();
  double *r = r_.data(), *s = s_.data();
  for (int k = kb; k < ke; ++k)
    rsPart_[k] =
        sumOverSlices(blockOf(k, n), n, [&](int o, int c) { return dot(r + o, s + o, c); });
}

// q = A p on the rows of the blocks [kb, ke), and p·q per block.
void ImplicitEuler::productBlocks(int kb, int ke) {
  const int n = A_.blockRows();
  double *p = p_.data(), *q = q_.data();
  const Block first = blockOf(kb, n), last = blockOf(ke - 1, n);
  A_.multiply(p, q, first.begin, last.begin + last.count);
  for (int k = kb; k < ke; ++k)
    pqPart_[k] =
        sumOverSlices(blockOf(k, n), n, [&](int o, int c) { return dot(p + o, q + o, c); });
}

// p = s + β p on the blocks [kb, ke).
void ImplicitEuler::directionBlocks(int kb, int ke, double beta) {
  const int n = A_.blockRows();
  double *p = p_.data(), *s = s_.data();
  for (int k = kb; k < ke; ++k) {
    const Block b = blockOf(k, n);
    for (int a = 0; a < 3; ++a)
      stepDirection(beta, s + a * n + b.begin, p + a * n + b.begin, b.count);
  }
}

// r·r and r·s with s = B r (after Δv += α p, r -= α q, when updating).
Residual ImplicitEuler::preconditioned(double alpha, bool updating) {
  const int n = A_.blockRows();
  Residual next;
  auto update = [&](int kb, int ke) { updateBlocks(kb, ke, alpha, updating); };
  forBlocks(n, update);
  next.rr = sumInOrder(rrPart_);
  if (preconditioner_ == Preconditioner::kMultigrid) {
    multigrid_.apply(A_, r_.data(), s_.data());
    auto rsAfterCycle = [&](int kb, int ke) { residualDotsAfterCycle(kb, ke); };
    forBlocks(n, rsAfterCycle);
  }
  next.rz = sumInOrder(rsPart_);
  return next;
}

// One iteration is three passes over the blocks, each split over the threads: q = A p with p·q; Δv
// and r updated with r·r, and s = B r with r·s (block Jacobi; the multigrid cycle runs on the
// calling thread, then r·s); p = s + β p.
int ImplicitEuler::solve(double target) {
  const int n = A_.blockRows(), m = 3 * n;
  const int limit = maxIterations_ > 0 ? maxIterations_ : 10 * m;
  auto product = [&](int kb, int ke) { productBlocks(kb, ke); };
  double beta = 0.0;
  auto direction = [&](int kb, int ke) { directionBlocks(kb, ke, beta); };
  const Residual start = preconditioned(0.0, false);
  p_ = s_;
  const ConjugateGradientsResult result = conjugateGradients(
      start,
      [&] {  // q = A p, p·q
        forBlocks(n, product);
        return sumInOrder(pqPart_);
      },
      [&](double a) {  // Δv += α p, r -= α q, s = B r
        return preconditioned(a, true);
      },
      [&](double b) {  // p = s + β p
        beta = b;
        forBlocks(n, direction);
      },
      [&](int it, double rr) { return it >= limit || !(std::sqrt(rr) > target); });
  return result.iterations;
}

// Δv = 0 but the pins' prescribed Δv: r = b with the pins' entries 0 (A's pin columns are
// zero, A_pp = I and b_p = z_p), no product needed.
void ImplicitEuler::startFromZero(const MechanicalSystem& ms) {
  const int n = A_.blockRows();
  dv_.setZero();
  r_ = b_;
  for (const Pin& pin : ms.pins())
    for (int c = 0; c < 3; ++c) {
      dv_[c * n + pin.particle] = z_(c, pin.particle);
      r_[c * n + pin.particle] = 0.0;
    }
}

// c with (Vᵀ A V) c = Vᵀ b over the free particles, V the last k Δv (last_) and A V in lastA_.
// A pinned row of A is the identity and would outweigh the free rows (whose scale is the
// masses): the pins' entries of V are zeroed first, which leaves A V's free rows as they are
// (A's pin columns are zero).
Eigen::Vector3d ImplicitEuler::historyCoefficients(const MechanicalSystem& ms, int k) {
  const int n = A_.blockRows(), m = 3 * n;
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int a = 0; a < k; ++a) {
    for (const Pin& pin : ms.pins())
      for (int c = 0; c < 3; ++c) last_[a][c * n + pin.particle] = 0.0;
    multiply(last_[a].data(), lastA_[a].data());
  }
  for (int a = 0; a < k; ++a) {
    rhs[a] = dot(last_[a].data(), b_.data(), m);
    for (int c = 0; c < k; ++c) G(a, c) = dot(last_[a].data(), lastA_[c].data(), m);
  }
  return G.ldlt().solve(rhs);
}

void ImplicitEuler::warmStart(const MechanicalSystem& ms, double t, double h) {
  const int n = A_.blockRows();
  // A jump in time (a reset) or a new h starts the history again.
  if (t != historyEnd_ || h != historyStep_) history_ = 0;
  const int k = std::min(history_, warmStartHistory_);
  if (k == 0) {
    startFromZero(ms);
    return;
  }
  // dv = V c with (Vᵀ A V) c = Vᵀ b over the free particles.
  const Eigen::Vector3d coefficient = historyCoefficients(ms, k);
  if (!coefficient.allFinite()) {
    startFromZero(ms);
    return;
  }
  dv_.setZero();
  for (int a = 0; a < k; ++a) dv_ += coefficient[a] * last_[a];
  for (const Pin& pin : ms.pins())
    for (int c = 0; c < 3; ++c) dv_[c * n + pin.particle] = z_(c, pin.particle);
  // r = b - A dv, from the product rather than from A V c: nearly dependent columns of V (a
  // cloth at rest) make c large and that shortcut inexact. Where round-off has spoilt the
  // guess, it is worse than none: start from Δv = 0 instead.
  multiply(dv_.data(), r_.data());
  r_ = b_ - r_;
  double fromZero = b_.squaredNorm();  // |r|² from Δv = 0: b's without the pins' entries
  for (const Pin& pin : ms.pins())
    for (int c = 0; c < 3; ++c) fromZero -= b_[c * n + pin.particle] * b_[c * n + pin.particle];
  if (!(r_.squaredNorm() <= fromZero)) startFromZero(ms);
}

void ImplicitEuler::fail(MechanicalSystem& ms, double h, const char* why) {
  stats_.converged = false;
  stats_.diverged = true;
  stats_.explain(why);
  // The step has no result: a state that is not finite, so that every caller sees it, and no
  // history (the next step, after a reset, starts afresh).
  fit(next_, ms.state().size());
  next_.setConstant(std::numeric_limits<double>::quiet_NaN());
  history_ = 0;
  ms.exchangeState(next_, ms.time() + h);
}

// The system as a MechanicalSystem without rigid constraints, or std::invalid_argument.
MechanicalSystem& ImplicitEuler::mechanicalOf(ParticleSystem& system) const {
  auto* msp = dynamic_cast<MechanicalSystem*>(&system);
  if (!msp)
    throw std::invalid_argument("solver i (" + std::string(name()) +
                                ") needs a mechanical "
                                "system (particles with masses and forces); system '" +
                                std::string(system.name()) + "' is not one");
  MechanicalSystem& ms = *msp;
  // Its step uses F and ∂F/∂x from MechanicalSystem::forces, which the rigid constraints'
  // force is not part of (constraints/rigid_constraints.h): it would step them as if they were
  // absent.
  if (!ms.rigidConstraints().empty())
    throw std::invalid_argument("solver i (" + std::string(name()) +
                                ") cannot step rigid constraints (it has no Jacobian of their "
                                "force); system '" +
                                std::string(system.name()) + "' has " +
                                std::to_string(ms.rigidConstraints().list().size()) +
                                " of them: use solver r, a, t, e or v");
  return ms;
}

// F at the start of the step; and -h² ∂F/∂x - h ∂F/∂v and (∂F/∂x) v there, which is what
// the matrix and the right-hand side take of the force Jacobians (their combined form).
void ImplicitEuler::jacobians(const MechanicalSystem& ms, double h) {
  const int n = ms.particleCount();
  const State& X = ms.state();
  const ConstPoints x = positions(X), v = velocities(X);
  J_.setCombination(-(h * h), -h, v);
  J_.setZero();
  ms.forcesAndJacobians(x, v, ms.time(), Points(F_.data(), 3, n), J_);
}

// Pins: the Δv their trajectory prescribes, z_p = v_p(t + h) - v_p.
void ImplicitEuler::prescribePins(const MechanicalSystem& ms, double h) {
  const ConstPoints v = velocities(ms.state());
  z_.setZero();
  const PinOffset next = ms.pinMotion(ms.time() + h);
  for (const Pin& pin : ms.pins()) z_.col(pin.particle) = next.v - v.col(pin.particle);
}

// The pins' share of b, moved_j = Σ_p A_jp z_p, pin by pin in particle order (a particle beside
// several pins sums their shares in that order). Only A's upper triangle is stored: J_.sum(k)
// of block (p, j) is the block (min, max).
void ImplicitEuler::movePins() {
  const int n = A_.blockRows();
  moved_.setZero();
  for (int p = 0; p < n; ++p) {
    if (!pinned_[p]) continue;
    for (int k = J_.rowBegin(p); k < J_.rowEnd(p); ++k) {
      const int j = J_.column(k);
      if (j == p || pinned_[j]) continue;
      const Eigen::Matrix3d& Ak = J_.sum(k);  // A_pj if p < j, else A_jp
      if (p < j)
        moved_.col(j).noalias() += Ak.transpose() * z_.col(p);
      else
        moved_.col(j).noalias() += Ak * z_.col(p);
    }
  }
}

// A = M - h ∂F/∂v - h² ∂F/∂x and b = h (F + h ∂F/∂x v), with the pinned particles' rows and
// columns eliminated: b_i -= A_ip z_p (moved_), then A_ip = A_pi = 0, A_pp = I, b_p = z_p. Every
// row on its own (fillRows), the rows split over threads.
void ImplicitEuler::fill(const Eigen::VectorXd& m, double h) {
  const int n = A_.blockRows();
  auto rows = [&](int kb, int ke) {
    fillRows(blockOf(kb, n).begin, blockOf(ke - 1, n).begin + blockOf(ke - 1, n).count, m, h);
  };
  forBlocks(n, rows);
}

// A force so large that |b| overflows would make the target infinite and "converge" at
// once with Δv = 0: that, like a non-finite residual or Δv, is a divergence. False: the step
// failed.
bool ImplicitEuler::checkRightHandSide(MechanicalSystem& ms, double h, double bNorm) {
  if (std::isfinite(bNorm)) return true;
  fail(ms, h,
       "implicit Euler: the right-hand side h (F + h dF/dx v) is not finite or its norm "
       "overflows (the forces are too large)");
  return false;
}

// The multigrid hierarchy for this step's A (built once per pattern, refreshed after).
void ImplicitEuler::prepareMultigrid(ConstPoints x) {
  if (preconditioner_ != Preconditioner::kMultigrid) return;
  if (multigridBuilt_) {
    multigrid_.refresh(A_, x);
  } else {
    multigrid_.build(A_, x, pinned_);
    multigridBuilt_ = true;
  }
}

// The solve's statistics; a residual or Δv that is not finite fails the step (false), one
// above the target is reported as not converged.
bool ImplicitEuler::checkSolution(MechanicalSystem& ms, double h, int iterations, double target) {
  const double residual = r_.norm();
  stats_.linearIterations = iterations;
  if (!std::isfinite(residual) || !dv_.allFinite()) {
    fail(ms, h,
         "implicit Euler: conjugate gradients gave a residual or a velocity change that "
         "is not finite");
    return false;
  }
  if (!(residual <= target)) {
    stats_.converged = false;
    stats_.explain(
        "implicit Euler: conjugate gradients stopped after %.0f iterations with residual %.3g "
        "(target %.3g); try a smaller step",
        iterations, residual, target);
  }
  return true;
}

// v' = v + Δv, x' = x + h v'; this step's Δv joins the history.
void ImplicitEuler::update(MechanicalSystem& ms, double h) {
  const int n = ms.particleCount();
  const State& X = ms.state();
  const double t = ms.time();
  const ConstPoints x = positions(X), v = velocities(X);
  // v' = v + Δv, x' = x + h v'
  fit(next_, X.size());
  Points xn = positions(next_), vn = velocities(next_);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) vn(a, i) = v(a, i) + dv_[a * n + i];
  xn = x + h * vn;
  // History: this step's Δv becomes the latest (dv_ is overwritten by the next warm start).
  for (int k = kHistory - 1; k > 0; --k) last_[k].swap(last_[k - 1]);
  last_[0].swap(dv_);
  history_ = std::min(history_ + 1, kHistory);
  historyEnd_ = t + h;
  historyStep_ = h;
  ms.exchangeState(next_, t + h);
}

void ImplicitEuler::takeStep(ParticleSystem& system, double h) {
  MechanicalSystem& ms = mechanicalOf(system);
  if (seenSystem_ != ms.id() || seenVersion_ != ms.structureVersion() ||
      seenParticles_ != ms.particleCount())
    rebuildPattern(ms);
  const double t = ms.time();
  const Eigen::VectorXd& m = ms.masses();

  jacobians(ms, h);
  prescribePins(ms, h);
  movePins();
  fill(m, h);
  stats_ = StepStats{};
  const double bNorm = b_.norm();
  if (!checkRightHandSide(ms, h, bNorm)) return;
  prepareMultigrid(positions(ms.state()));
  warmStart(ms, t, h);
  const double target = std::max(relTol_ * bNorm, absTol_ * m.sum());
  const int iterations = solve(target);
  if (!checkSolution(ms, h, iterations, target)) return;
  update(ms, h);
}

}  // namespace a3
