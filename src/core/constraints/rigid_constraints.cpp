#include "constraints/rigid_constraints.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "linalg/row_solver.h"

namespace a3 {

void RigidConstraints::add(std::unique_ptr<BilateralConstraint> constraint, int particles) {
  if (!constraint) throw std::invalid_argument("no constraint given");
  if (constraint->lastParticle() >= particles) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s names particle %d, but the system has %d particles",
                  constraint->describe().c_str(), constraint->lastParticle(), particles);
    throw std::invalid_argument(buf);
  }
  first_.push_back(rows());
  rows_.resize(rows_.size() + constraint->rows());
  const int m = rows();
  for (Eigen::VectorXd* v : {&diag_, &inverse_, &rhs_, &r_, &z_, &p_, &q_}) v->setZero(m);
  lambda_.conservativeResize(m);
  lambda_.tail(constraint->rows()).setZero();
  const int reach = std::max<int>(static_cast<int>(spread_.cols()), constraint->lastParticle() + 1);
  spread_.setZero(3, reach);
  list_.push_back(std::move(constraint));
}

void RigidConstraints::setFeedback(double stiffness, double damping) {
  if (!(stiffness >= 0.0) || !std::isfinite(stiffness) || !(damping >= 0.0) ||
      !std::isfinite(damping))
    throw std::invalid_argument("the constraint feedback k_s and k_d must be finite and >= 0");
  stiffness_ = stiffness;
  damping_ = damping;
}

void RigidConstraints::setTolerance(double relative, double absolute) {
  if (!(relative >= 0.0) || !std::isfinite(relative) || !(absolute >= 0.0) ||
      !std::isfinite(absolute) || (relative == 0.0 && absolute == 0.0))
    throw std::invalid_argument(
        "the constraint solve's tolerances must be finite and >= 0, not both 0");
  relTol_ = relative;
  absTol_ = absolute;
}

void RigidConstraints::setCompliance(double epsilon) {
  if (!(epsilon > 0.0 && epsilon < 1.0))
    throw std::invalid_argument("the constraint compliance must lie in (0, 1)");
  epsilon_ = epsilon;
}

void RigidConstraints::evaluate(ConstPoints x, ConstPoints v) const {
  for (std::size_t c = 0; c < list_.size(); ++c) list_[c]->evaluate(x, v, &rows_[first_[c]]);
}

RowSolver RigidConstraints::rowSolver(const Eigen::VectorXd& w) const {
  return RowSolver(
      rows_.data(), rows(), w.data(), epsilon_,
      {diag_.data(), inverse_.data(), r_.data(), z_.data(), p_.data(), q_.data(), spread_.data()});
}

double RigidConstraints::target(double bb) const {
  return std::max(relTol_ * std::sqrt(bb), absTol_);
}

int RigidConstraints::iterationLimit() const {
  return maxIterations_ > 0 ? maxIterations_ : 10 * rows() + 20;
}

RigidSolveStats RigidConstraints::solve(const Eigen::VectorXd& w, const Eigen::VectorXd& b,
                                        Eigen::VectorXd& y, bool warm) const {
  const RowSolver solver = rowSolver(w);
  RigidSolveStats stats;
  const double bb = solver.scale(b.data());
  const double bNorm = std::sqrt(bb);
  stats.rhs = bNorm;
  stats.target = target(bb);
  const int limit = iterationLimit();
  const ConjugateGradientsResult result = solver.solve(
      b.data(), y.data(), warm, bb,
      [&](int it, double rr) { return it >= limit || !(std::sqrt(rr) > stats.target); });
  stats.iterations = result.iterations;
  stats.residual = std::sqrt(result.rr);
  stats.finite = std::isfinite(stats.residual) && y.allFinite();
  if (!stats.finite) {
    y.setZero();
    stats.converged = false;
    stats.unmet = 1.0;
    return stats;
  }
  stats.converged = stats.residual <= stats.target;
  // b - J W Jᵀ y relative to |b| (nothing when it is within the absolute tolerance, as all of a
  // b below it may be).
  const double unmet = solver.unmet(y.data());
  stats.unmet = unmet > absTol_ ? unmet / bNorm : 0.0;
  return stats;
}

void RigidConstraints::addWeightedTranspose(const Eigen::VectorXd& w, const Eigen::VectorXd& y,
                                            Points out) const {
  rowSolver(w).addWeightedTranspose(y.data(), out);
}

void RigidConstraints::addForces(ConstPoints x, ConstPoints v, const Eigen::VectorXd& w,
                                 Points a) const {
  if (list_.empty()) return;
  const auto guard = lockScratch();
  evaluate(x, v);
  // b_k = -J̇_k q̇ - J_k a - k_s C_k - k_d Ċ_k
  for (int k = 0; k < rows(); ++k) {
    const ConstraintRow& r = rows_[k];
    const double ja = r.gi.dot(a.col(r.i)) + r.gj.dot(a.col(r.j));
    rhs_[k] = -r.jdotv - ja - stiffness_ * r.c - damping_ * r.rate(v);
  }
  // From λ = 0, not from the last evaluation's λ: evalF's result must not depend on what was
  // evaluated before it (the stages of a step, other threads), only on (x, v, t).
  last_ = solve(w, rhs_, lambda_, false);
  ++solves_;
  iterations_ += static_cast<std::uint64_t>(last_.iterations);
  // q̈ = a + W Jᵀ λ
  addWeightedTranspose(w, lambda_, a);
}

void RigidConstraints::addConstraintForces(Points f) const {
  // f_i += Σ_k ∂C_k/∂x_i λ_k
  for (int k = 0; k < rows(); ++k) {
    const ConstraintRow& r = rows_[k];
    f.col(r.i) += lambda_[k] * r.gi;
    f.col(r.j) += lambda_[k] * r.gj;
  }
}

double RigidConstraints::violation(ConstPoints x) const {
  const auto guard = lockScratch();
  evaluate(x, x);  // J̇ q̇ is not used: the positions stand in for the velocities
  double worst = 0.0;
  for (const ConstraintRow& r : rows_) worst = std::max(worst, std::abs(r.c));
  return worst;
}

double RigidConstraints::rateViolation(ConstPoints x, ConstPoints v) const {
  const auto guard = lockScratch();
  evaluate(x, v);
  double worst = 0.0;
  for (const ConstraintRow& r : rows_) worst = std::max(worst, std::abs(r.rate(v)));
  return worst;
}

std::optional<std::string> RigidConstraints::findDivergence(ConstPoints x,
                                                            const Eigen::VectorXd& w) const {
  if (list_.empty()) return std::nullopt;
  char buf[400];
  const auto guard = lockScratch();
  evaluate(x, x);
  for (std::size_t c = 0; c < list_.size(); ++c) {
    const BilateralConstraint& con = *list_[c];
    for (int k = first_[c]; k < first_[c] + con.rows(); ++k) {
      const ConstraintRow& r = rows_[k];
      const double C = std::abs(r.c);
      const bool pinned = w[r.i] == 0.0 && w[r.j] == 0.0;
      if (pinned && C > kPinnedFraction * con.scale()) {
        std::snprintf(buf, sizeof buf,
                      "the %s cannot hold: it is violated by %.3g and every particle it touches "
                      "is pinned (the pins conflict with it)",
                      con.describe().c_str(), r.c);
        return std::string(buf);
      }
      if (!(C <= kBrokenFraction * con.scale())) {
        std::snprintf(buf, sizeof buf,
                      "the %s is broken: violated by %.3g, more than %g of its scale %g (the "
                      "constraints conflict, or drift: the feedback k_s, k_d or the projection "
                      "hold them)",
                      con.describe().c_str(), r.c, kBrokenFraction, con.scale());
        return std::string(buf);
      }
    }
  }
  if (!last_.finite)
    return std::string(
        "the rigid constraints' solve gave a multiplier that is not finite (the forces are "
        "not finite)");
  if (last_.unmet > kConflictShare) {
    std::snprintf(buf, sizeof buf,
                  "the rigid constraints conflict: J W J^T is singular and they disagree, with "
                  "each other or with the pins (their force leaves %.3g%% of the acceleration "
                  "they need unmet)",
                  100 * last_.unmet);
    return std::string(buf);
  }
  return std::nullopt;
}

void RigidConstraints::draw(ConstPoints x, Geometry& out) const {
  for (const auto& c : list_) c->draw(x, out);
}

}  // namespace a3
