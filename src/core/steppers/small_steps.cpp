#include "steppers/small_steps.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "a3/mechanical_system.h"
#include "constraints/rigid_constraints.h"

namespace a3 {

void SmallSteps::configure(const StepperOptions& options) {
  substeps_ = options.substeps > 0 ? options.substeps : kDefaultSubsteps;
  iterations_ = std::max(1, options.iterations);
}

void SmallSteps::gather(const MechanicalSystem& system) {
  std::vector<DistanceRow> rows;
  colliders_.clear();
  for (const auto& projection : system.projections()) {
    const std::size_t before = rows.size();
    if (!projection->distanceRows(rows)) {
      rows.resize(before);
      colliders_.push_back(projection.get());
    }
  }
  forces_.clear();
  for (const auto& effect : system.effects()) {
    const std::size_t before = rows.size();
    if (!effect->distanceRows(rows)) {
      rows.resize(before);
      forces_.push_back(effect.get());
    }
  }
  rows_.build(rows, system.inverseMasses());
  int rigid = 0;
  for (const auto& c : system.rigidConstraints().list()) rigid = std::max(rigid, c->rows());
  rigidRows_.resize(rigid);
  systemId_ = system.id();
  version_ = system.structureVersion();
}

void SmallSteps::takeStep(ParticleSystem& system, double h) {
  const MechanicalSystem* mech = system.mechanical();
  if (!mech)
    throw std::invalid_argument("solver x (" + std::string(name()) +
                                ") needs a mechanical system (positions and velocities); system '" +
                                std::string(system.name()) + "' is not one");
  if (mech->id() != systemId_ || mech->structureVersion() != version_) gather(*mech);
  const int n = mech->particleCount();
  next_ = system.state();
  if (f_.cols() != n) {
    f_.resize(3, n);
    x0_.resize(3, n);
  }
  Points x = positions(next_);
  Points v = velocities(next_);
  const double t = system.time();
  const double hs = h / substeps_;
  for (int s = 0; s < substeps_; ++s) substep(*mech, x, v, t + s * hs, hs);
  stats_ = StepStats{};
  stats_.substeps = substeps_;
  system.exchangeState(next_, t + h);
}

void SmallSteps::substep(const MechanicalSystem& system, Points x, Points v, double t, double hs) {
  const int n = system.particleCount();
  const Eigen::VectorXd& w = system.inverseMasses();
  Points f(f_.data(), 3, n);
  f.setZero();
  const ConstPoints cx(x.data(), 3, n), cv(v.data(), 3, n);
  for (const Effect* e : forces_) e->addForces(cx, cv, t, f);
  // v += h M⁻¹ F, x₀ = x, x += h v (pinned particles, of w = 0, are placed below)
  for (int i = 0; i < n; ++i) v.col(i) += (hs * w[i]) * f.col(i);
  x0_ = x;
  x += hs * v;
  const PinOffset o = system.pinMotion(t + hs);
  for (const Pin& p : system.pins()) x.col(p.particle) = p.anchor + o.d;
  rows_.begin(hs, x, kWarmStart);
  const ConstPoints x0(x0_.data(), 3, n);
  for (int it = 0; it < iterations_; ++it) {
    rows_.sweep(x, x0);
    if (!rigidRows_.empty()) projectRigid(system, x, cv);
  }
  // v = (x - x₀) / h, the pins' their path's; then the projections that give no rows (the
  // colliders) hold x and v at the end of every substep, as they do after a step, and the pins
  // are put back on their path.
  v = (x - x0) / hs;
  for (const Pin& p : system.pins()) v.col(p.particle) = o.v;
  for (const Projection* c : colliders_) c->project(x, v, x0, t + hs, hs);
  for (const Pin& p : system.pins()) {
    x.col(p.particle) = p.anchor + o.d;
    v.col(p.particle) = o.v;
  }
}

void SmallSteps::projectRigid(const MechanicalSystem& system, Points x, ConstPoints v) {
  const Eigen::VectorXd& w = system.inverseMasses();
  for (const auto& c : system.rigidConstraints().list()) {
    c->evaluate(ConstPoints(x.data(), 3, x.cols()), v, rigidRows_.data());
    for (int r = 0; r < c->rows(); ++r) {
      const ConstraintRow& row = rigidRows_[r];
      // Δλ = -C / (w_i |∇_i C|² + w_j |∇_j C|²), x += W ∇C Δλ
      const double denom = w[row.i] * row.gi.squaredNorm() + w[row.j] * row.gj.squaredNorm();
      if (denom == 0.0) continue;
      const double dl = -row.c / denom;
      x.col(row.i) += (w[row.i] * dl) * row.gi;
      if (row.j != row.i) x.col(row.j) += (w[row.j] * dl) * row.gj;
    }
  }
}

}  // namespace a3
