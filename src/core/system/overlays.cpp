#include "system/overlays.h"

#include <algorithm>

#include "a3/mechanical_system.h"
#include "constraints/rigid_constraints.h"
#include "forces/springs.h"
#include "projections/strain_limit.h"

namespace a3 {

namespace {
/// The stretch drawn red when the scene has no strain limit.
constexpr double kDefaultStrainScale = 0.1;
}  // namespace

void springStretch(const MechanicalSystem& system, ConstPoints x, Eigen::VectorXd& stretch) {
  stretch.setZero(x.cols());
  for (const auto& effect : system.effects()) {
    const auto* springs = dynamic_cast<const Springs*>(effect.get());
    if (!springs) continue;
    for (int s = 0; s < springs->size(); ++s) {
      const double r = springs->restLength(s);
      if (springs->kind(s) == SpringKind::kFlex || !(r > 0)) continue;
      const int i = springs->first(s), j = springs->second(s);
      // ε = |x_i - x_j| / r - 1
      const double e = (x.col(i) - x.col(j)).norm() / r - 1.0;
      stretch[i] = std::max(stretch[i], e);
      stretch[j] = std::max(stretch[j], e);
    }
  }
}

void constraintForces(const MechanicalSystem& system, const State& X, double t,
                      Eigen::Matrix3Xd& forces) {
  const RigidConstraints& rigid = system.rigidConstraints();
  if (rigid.empty()) {
    forces.resize(3, 0);
    return;
  }
  // evalF solves (J W Jᵀ + ε D) λ = b at X; f = Jᵀ λ of that solve.
  State dXdt(X.size());
  system.evalF(X, t, dXdt);
  forces.setZero(3, system.particleCount());
  const auto guard = rigid.lockScratch();
  rigid.addConstraintForces(Points(forces.data(), 3, forces.cols()));
}

void describeOverlays(const ParticleSystem& system, unsigned which, Geometry& out) {
  OverlayData& o = out.overlays;
  o = OverlayData{};
  const MechanicalSystem* mech = system.mechanical();
  if (!mech || which == 0) return;
  const State& X = system.state();
  const ConstPoints x = positions(X);
  if (which & kStrainOverlay) {
    springStretch(*mech, x, o.strain);
    o.strainScale = kDefaultStrainScale;
    for (const auto& p : mech->projections())
      if (const auto* limit = dynamic_cast<const StrainLimit*>(p.get()))
        o.strainScale = limit->params().max;
  }
  if (which & kContactOverlay)
    for (const auto& p : mech->projections()) p->describeContacts(x, o.contacts);
  if (which & kForceOverlay) constraintForces(*mech, X, system.time(), o.constraintForces);
  if (which & kVelocityOverlay) o.velocities = velocities(X);
}

}  // namespace a3
