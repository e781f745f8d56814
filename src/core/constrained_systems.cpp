#include "a3/constrained_systems.h"

#include <cmath>
#include <stdexcept>

#include "a3/circle_constraint.h"
#include "a3/gravity.h"
#include "a3/rod_constraint.h"
#include "a3/viscous_drag.h"

namespace a3 {

namespace {
// Gravity g (0, -1, 0) and viscous drag, the effects every system here has when nonzero.
void addGravityAndDrag(MechanicalSystem& s, double gravity, double drag) {
  if (!std::isfinite(gravity)) throw std::invalid_argument("gravity must be finite");
  if (!(drag >= 0.0) || !std::isfinite(drag))
    throw std::invalid_argument("drag must be finite and >= 0");
  if (gravity != 0)
    s.addEffect(std::make_unique<Gravity>(s.masses(), Eigen::Vector3d(0, -gravity, 0)));
  if (drag > 0) s.addEffect(std::make_unique<ViscousDrag>(drag));
}
}  // namespace

Eigen::Vector3d beadPosition(const BeadParams& p, double angle) {
  const Eigen::Vector3d n = p.normal.normalized();
  // e_down: -y without its component along n; on a level wire, any unit vector of its plane.
  Eigen::Vector3d down = -Eigen::Vector3d::UnitY() + n.y() * n;
  if (down.norm() < 1e-12) {
    Eigen::Index axis = 0;
    n.cwiseAbs().minCoeff(&axis);
    down = n.cross(Eigen::Vector3d::Unit(axis));
  }
  down.normalize();
  // x(θ) = c + R (cos θ e_down + sin θ n × e_down)
  return p.centre + p.radius * (std::cos(angle) * down + std::sin(angle) * n.cross(down));
}

std::unique_ptr<MechanicalSystem> makeBead(const BeadParams& p) {
  auto s = std::make_unique<MechanicalSystem>("bead");
  // The constraint checks the wire before the bead's position is computed from it.
  auto wire = std::make_unique<CircleConstraint>(0, p.centre, p.radius, p.normal);
  if (!std::isfinite(p.startAngle)) throw std::invalid_argument("the start angle must be finite");
  s->addParticle(beadPosition(p, p.startAngle), p.mass);
  addGravityAndDrag(*s, p.gravity, p.drag);
  s->addRigidConstraint(std::move(wire));
  controlDrift(*s, p.drift);
  s->finalize();
  return s;
}

std::unique_ptr<MechanicalSystem> makeRodPendulum(const RodPendulumParams& p) {
  auto s = std::make_unique<MechanicalSystem>("rod-pendulum");
  const int anchor = s->addParticle(p.anchor, p.mass);
  const int bob = s->addParticle(p.start, p.mass);
  s->pin(anchor);
  addGravityAndDrag(*s, p.gravity, p.drag);
  s->addRigidConstraint(std::make_unique<RodConstraint>(bob, anchor, (p.start - p.anchor).norm()));
  controlDrift(*s, p.drift);
  s->finalize();
  return s;
}

std::unique_ptr<MechanicalSystem> makeDoublePendulum(const DoublePendulumParams& p) {
  if (!std::isfinite(p.angle1) || !std::isfinite(p.angle2))
    throw std::invalid_argument("the double pendulum's angles must be finite");
  auto s = std::make_unique<MechanicalSystem>("double-pendulum");
  // x_k = x_{k-1} + L_k (sin θ_k, -cos θ_k, 0)
  const Eigen::Vector3d x1 =
      p.anchor + p.length1 * Eigen::Vector3d(std::sin(p.angle1), -std::cos(p.angle1), 0);
  const Eigen::Vector3d x2 =
      x1 + p.length2 * Eigen::Vector3d(std::sin(p.angle2), -std::cos(p.angle2), 0);
  const int anchor = s->addParticle(p.anchor, 1.0);
  const int first = s->addParticle(x1, p.mass1);
  const int second = s->addParticle(x2, p.mass2);
  s->pin(anchor);
  addGravityAndDrag(*s, p.gravity, p.drag);
  s->addRigidConstraint(std::make_unique<RodConstraint>(first, anchor, p.length1));
  s->addRigidConstraint(std::make_unique<RodConstraint>(second, first, p.length2));
  controlDrift(*s, p.drift);
  s->finalize();
  return s;
}

RodChainParams RodChainParams::rope() {
  RodChainParams p;
  p.links = 30;
  p.linkLength = 0.05;
  p.mass = 0.05;
  p.drag = 0.01;
  return p;
}

std::unique_ptr<MechanicalSystem> makeRodChain(const RodChainParams& p) {
  if (p.links < 1) throw std::invalid_argument("a chain of rods needs at least 1 link");
  auto s = std::make_unique<MechanicalSystem>("rod-chain");
  for (int k = 0; k <= p.links; ++k)
    s->addParticle(p.anchor + Eigen::Vector3d(k * p.linkLength, 0, 0), p.mass);
  s->pin(0);
  addGravityAndDrag(*s, p.gravity, p.drag);
  for (int k = 0; k < p.links; ++k)
    s->addRigidConstraint(std::make_unique<RodConstraint>(k + 1, k, p.linkLength));
  controlDrift(*s, p.drift);
  s->finalize();
  return s;
}

}  // namespace a3
