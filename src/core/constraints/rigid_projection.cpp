#include "constraints/rigid_projection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "a3/mechanical_system.h"
#include "constraints/rigid_constraints.h"
#include "linalg/gauss_newton.h"

namespace a3 {

RigidProjection::RigidProjection(const MechanicalSystem& system, double tolerance, int iterations)
    : system_(system),
      set_(system.rigidConstraints()),
      w_(system.inverseMasses()),
      tolerance_(tolerance),
      iterations_(iterations) {
  if (!(tolerance > 0.0)) throw std::invalid_argument("the projection's tolerance must be > 0");
  if (iterations < 1) throw std::invalid_argument("the projection needs at least one iteration");
}

void RigidProjection::project(Points x, Points v, ConstPoints, double t, double) const {
  const int m = set_.rows();
  if (m == 0) return;
  const auto guard = set_.lockScratch();  // the set's rows, and rhs_, y_, stats_
  // The pins where they are prescribed to be at t.
  const PinOffset o = system_.pinMotion(t);
  for (int k = 0; k < static_cast<int>(system_.pins().size()); ++k) {
    x.col(system_.pins()[k].particle) = system_.pinPosition(k, t);
    v.col(system_.pins()[k].particle) = o.v;
  }
  if (rhs_.size() != m) {
    rhs_.setZero(m);
    y_.setZero(m);
  }
  const ConstPoints cx(x.data(), 3, x.cols()), cv(v.data(), 3, v.cols());
  stats_ = RigidProjectionStats{};
  // A row of pinned particles only cannot move: it is left out of the solve and of the test.
  auto worst = [&] {
    double c = 0.0;
    for (int k = 0; k < m; ++k) {
      const ConstraintRow& r = set_.row(k);
      if (w_[r.i] != 0.0 || w_[r.j] != 0.0) c = std::max(c, std::abs(r.c));
    }
    return c;
  };
  // Positions: Gauss-Newton while max |C| > tolerance.
  const int limit = set_.iterationLimit();
  const GaussNewtonResult projected = gaussNewtonProject(
      x, rhs_.data(), y_.data(),
      [&](Points) {
        set_.evaluate(cx, cv);
        stats_.violation = worst();
        return set_.rowSolver(w_);
      },
      [&](int it) { return !(stats_.violation > tolerance_) || it >= iterations_; },
      [&](int it, double rr, double cc) {
        return it >= limit || !(std::sqrt(rr) > set_.target(cc));
      });
  stats_.newtonIterations = projected.corrections;
  stats_.converged = stats_.violation <= tolerance_;
  // Velocities: v ← v + W Jᵀ μ with (J W Jᵀ + ε D) μ = -J v, at the corrected positions.
  for (int k = 0; k < m; ++k) rhs_[k] = -set_.row(k).rate(cv);
  stats_.velocityIterations = set_.solve(w_, rhs_, y_, false).iterations;
  set_.addWeightedTranspose(w_, y_, v);
}

}  // namespace a3
