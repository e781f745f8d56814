#include "a3/implicit_euler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "a3/mechanical_system.h"

namespace a3 {

void ImplicitEuler::rebuildPattern(const MechanicalSystem& ms) {
  const int n = ms.particleCount();
  const State& X = ms.state();
  J_.beginPattern(n);
  ms.addForceJacobians(positions(X), velocities(X), ms.time(), J_);
  J_.endPattern();

  // The scalar pattern: each 3×3 block (i, j) fills rows 3i..3i+2, columns 3j..3j+2.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * static_cast<std::size_t>(J_.blockCount()));
  for (int i = 0; i < n; ++i)
    for (int k = J_.rowBegin(i); k < J_.rowEnd(i); ++k)
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) entries.emplace_back(3 * i + a, 3 * J_.column(k) + c, 1.0);
  A_.resize(3 * n, 3 * n);
  A_.setFromTriplets(entries.begin(), entries.end());
  A_.makeCompressed();

  // Row-major and sorted: row 3i+a holds the blocks of row i in order, three values each.
  blockOffset_.assign(3 * static_cast<std::size_t>(J_.blockCount()), 0);
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  for (int i = 0; i < n; ++i)
    for (int k = J_.rowBegin(i); k < J_.rowEnd(i); ++k)
      for (int a = 0; a < 3; ++a) {
        const int off = outer[3 * i + a] + 3 * (k - J_.rowBegin(i));
        if (inner[off] != 3 * J_.column(k))
          throw std::logic_error("implicit Euler: unexpected sparse layout");
        blockOffset_[3 * k + a] = off;
      }

  pinned_.assign(n, 0);
  for (const Pin& p : ms.pins()) pinned_[p.particle] = 1;

  F_.resize(3, n);
  JxV_.resize(3, n);
  z_.resize(3, n);
  for (Eigen::VectorXd* v : {&b_, &r_, &p_, &q_, &s_, &invDiag_}) v->resize(3 * n);
  dv_.setZero(3 * n);  // the warm start of the first step
  seen_ = &ms;
  seenVersion_ = ms.structureVersion();
  seenParticles_ = n;
}

int ImplicitEuler::solve(double target) {
  const int limit = maxIterations_ > 0 ? maxIterations_ : 10 * static_cast<int>(b_.size());
  // r = b - A dv, s = P⁻¹ r (Jacobi), p = s
  r_.noalias() = A_ * dv_;
  r_ = b_ - r_;
  s_ = invDiag_.cwiseProduct(r_);
  p_ = s_;
  double rs = r_.dot(s_);
  int it = 0;
  while (it < limit && r_.norm() > target) {
    // q = A p, α = (r·s)/(p·q), dv += α p, r -= α q
    q_.noalias() = A_ * p_;
    const double pq = p_.dot(q_);
    if (!(pq > 0.0)) break;  // not positive definite along p (or NaN): give up
    const double alpha = rs / pq;
    dv_ += alpha * p_;
    r_ -= alpha * q_;
    // s = P⁻¹ r, β = (r·s)_new / (r·s)_old, p = s + β p
    s_ = invDiag_.cwiseProduct(r_);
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
  // columns eliminated: b_i -= A_ip z_p, then A_ip = A_pi = 0, A_pp = I, b_p = z_p.
  double* val = A_.valuePtr();
  Points b(b_.data(), 3, n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d jxv = Eigen::Vector3d::Zero();
    Eigen::Vector3d moved = Eigen::Vector3d::Zero();
    for (int k = J_.rowBegin(i); k < J_.rowEnd(i); ++k) {
      const int j = J_.column(k);
      jxv += J_.dx(k) * v.col(j);
      Eigen::Matrix3d Ak = -h * J_.dv(k) - (h * h) * J_.dx(k);
      if (i == j) Ak.diagonal().array() += m[i];
      if (pinned_[i] || pinned_[j]) {
        if (!pinned_[i]) moved += Ak * z_.col(j);
        if (i == j)
          Ak.setIdentity();
        else
          Ak.setZero();
      }
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) val[blockOffset_[3 * k + a] + c] = Ak(a, c);
      if (i == j)
        for (int a = 0; a < 3; ++a) invDiag_[3 * i + a] = Ak(a, a) > 0.0 ? 1.0 / Ak(a, a) : 1.0;
    }
    if (pinned_[i])
      b.col(i) = z_.col(i);
    else
      b.col(i) = h * (F_.col(i) + h * jxv) - moved;
  }

  // Warm start: last step's Δv, with the pins' prescribed values.
  for (int i = 0; i < n; ++i)
    if (pinned_[i]) dv_.segment<3>(3 * i) = z_.col(i);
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
  vn = v + Eigen::Map<const Eigen::Matrix3Xd>(dv_.data(), 3, n);
  xn = x + h * vn;
  ms.setState(next_, t + h);
}

}  // namespace a3
