#include "a3/implicit_euler.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "a3/mechanical_system.h"

namespace a3 {

namespace {
// A diagonal block's inverse for the block-Jacobi preconditioner; the inverse of its diagonal
// (or 1 where that is not positive) if the block is singular, which A's positive definiteness
// rules out but round-off on huge steps might not.
Eigen::Matrix3d preconditionerBlock(const Eigen::Matrix3d& D) {
  Eigen::Matrix3d inverse;
  bool invertible = false;
  D.computeInverseWithCheck(inverse, invertible, 1e-300);
  if (invertible && inverse.allFinite()) return inverse;
  inverse.setZero();
  for (int a = 0; a < 3; ++a) inverse(a, a) = D(a, a) > 0.0 ? 1.0 / D(a, a) : 1.0;
  return inverse;
}

// s = P⁻¹ r with P⁻¹ the inverses of A's diagonal blocks, entry (a, c) of particle i's at
// P[(3a + c) n + i]; vectors component-major.
void precondition(const double* __restrict P, const double* __restrict r, double* __restrict s,
                  int n) {
  const double *rx = r, *ry = r + n, *rz = r + 2 * n;
  for (int i = 0; i < n; ++i) {
    s[i] = P[i] * rx[i] + P[n + i] * ry[i] + P[2 * n + i] * rz[i];
    s[n + i] = P[3 * n + i] * rx[i] + P[4 * n + i] * ry[i] + P[5 * n + i] * rz[i];
    s[2 * n + i] = P[6 * n + i] * rx[i] + P[7 * n + i] * ry[i] + P[8 * n + i] * rz[i];
  }
}
}  // namespace

void ImplicitEuler::rebuildPattern(const MechanicalSystem& ms) {
  const int n = ms.particleCount();
  const State& X = ms.state();
  J_.beginPattern(n);
  ms.addForceJacobians(positions(X), velocities(X), ms.time(), J_);
  J_.endPattern();
  A_.setPattern(J_);

  pinned_.assign(n, 0);
  for (const Pin& p : ms.pins()) pinned_[p.particle] = 1;

  F_.resize(3, n);
  z_.resize(3, n);
  moved_.resize(3, n);
  for (Eigen::VectorXd* v : {&b_, &r_, &p_, &q_, &s_}) v->resize(3 * n);
  blockInverse_.setZero(9 * n);
  dv_.setZero(3 * n);  // the warm start of the first step
  seen_ = &ms;
  seenVersion_ = ms.structureVersion();
  seenParticles_ = n;
}

int ImplicitEuler::solve(double target) {
  const int n = A_.blockRows();
  const int limit = maxIterations_ > 0 ? maxIterations_ : 10 * 3 * n;
  // r = b - A dv, s = P⁻¹ r, p = s
  A_.multiply(dv_.data(), r_.data());
  r_ = b_ - r_;
  precondition(blockInverse_.data(), r_.data(), s_.data(), n);
  p_ = s_;
  double rs = r_.dot(s_);
  int it = 0;
  while (it < limit && r_.norm() > target) {
    // q = A p, α = (r·s)/(p·q), dv += α p, r -= α q
    A_.multiply(p_.data(), q_.data());
    const double pq = p_.dot(q_);
    if (!(pq > 0.0)) break;  // not positive definite along p (or NaN): give up
    const double alpha = rs / pq;
    dv_ += alpha * p_;
    r_ -= alpha * q_;
    // s = P⁻¹ r, β = (r·s)_new / (r·s)_old, p = s + β p
    precondition(blockInverse_.data(), r_.data(), s_.data(), n);
    const double rsNew = r_.dot(s_);
    p_ = s_ + (rsNew / rs) * p_;
    rs = rsNew;
    ++it;
  }
  return it;
}

void ImplicitEuler::takeStep(ParticleSystem& system, double h) {
  auto* msp = dynamic_cast<MechanicalSystem*>(&system);
  if (!msp)
    throw std::invalid_argument("solver i (" + std::string(name()) +
                                ") needs a mechanical "
                                "system (particles with masses and forces); system '" +
                                std::string(system.name()) + "' is not one");
  MechanicalSystem& ms = *msp;
  if (seen_ != &ms || seenVersion_ != ms.structureVersion() || seenParticles_ != ms.particleCount())
    rebuildPattern(ms);

  const int n = ms.particleCount();
  const State& X = ms.state();
  const double t = ms.time();
  const ConstPoints x = positions(X), v = velocities(X);
  const Eigen::VectorXd& m = ms.masses();

  // F, ∂F/∂x, ∂F/∂v at the start of the step.
  ms.forces(x, v, t, Points(F_.data(), 3, n));
  J_.setZero();
  ms.addForceJacobians(x, v, t, J_);

  // Pins: the Δv their trajectory prescribes, z_p = v_p(t + h) - v_p.
  z_.setZero();
  const PinOffset next = ms.pinMotion(t + h);
  for (const Pin& pin : ms.pins()) z_.col(pin.particle) = next.v - v.col(pin.particle);

  // A = M - h ∂F/∂v - h² ∂F/∂x and b = h (F + h ∂F/∂x v), with the pinned particles' rows and
  // columns eliminated: b_i -= A_ip z_p, then A_ip = A_pi = 0, A_pp = I, b_p = z_p. Only A's
  // upper triangle is stored: its block (i, j), j > i, moves A_ij z_j to row i and A_ijᵀ z_i to
  // row j; rows j > i are finished later, so row i's share is complete once row i is.
  moved_.setZero();
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d jxv = Eigen::Vector3d::Zero();
    for (int k = J_.rowBegin(i); k < J_.rowEnd(i); ++k) {
      const int j = J_.column(k);
      jxv.noalias() += J_.dx(k) * v.col(j);
      if (j < i) continue;  // below the diagonal: the transpose of block (j, i)
      Eigen::Matrix3d Ak = -(h * h) * J_.dx(k);
      if (J_.hasDv(k)) Ak -= h * J_.dv(k);
      if (i == j) {
        Ak.diagonal().array() += m[i];
        if (pinned_[i]) Ak.setIdentity();
        A_.setDiagonal(i, Ak);
        const Eigen::Matrix3d P = preconditionerBlock(Ak);
        for (int e = 0; e < 9; ++e) blockInverse_[e * n + i] = P(e / 3, e % 3);
        continue;
      }
      if (pinned_[i] || pinned_[j]) {
        if (!pinned_[i]) moved_.col(i).noalias() += Ak * z_.col(j);
        if (!pinned_[j]) moved_.col(j).noalias() += Ak.transpose() * z_.col(i);
        Ak.setZero();
      }
      A_.setUpper(A_.upperSlot(k), Ak);
    }
    const Eigen::Vector3d bi = pinned_[i]
                                   ? Eigen::Vector3d(z_.col(i))
                                   : Eigen::Vector3d(h * (F_.col(i) + h * jxv) - moved_.col(i));
    for (int a = 0; a < 3; ++a) b_[a * n + i] = bi[a];
  }

  // Warm start: last step's Δv, with the pins' prescribed values (vectors component-major).
  for (int i = 0; i < n; ++i)
    if (pinned_[i])
      for (int a = 0; a < 3; ++a) dv_[a * n + i] = z_(a, i);
  if (!dv_.allFinite()) dv_.setZero();
  const double target = std::max(relTol_ * b_.norm(), absTol_ * m.sum());
  const int iterations = solve(target);
  const double residual = r_.norm();

  stats_ = StepStats{};
  stats_.linearIterations = iterations;
  if (!(residual <= target)) {
    stats_.converged = false;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "implicit Euler: conjugate gradients stopped after %d iterations with "
                  "residual %.3g (target %.3g); try a smaller step",
                  iterations, residual, target);
    stats_.message = buf;
  }

  // v' = v + Δv, x' = x + h v'
  fit(next_, X.size());
  Points xn = positions(next_), vn = velocities(next_);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) vn(a, i) = v(a, i) + dv_[a * n + i];
  xn = x + h * vn;
  ms.exchangeState(next_, t + h);
}

}  // namespace a3
