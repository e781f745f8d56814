#include "systems/constrained_systems.h"

#include <any>
#include <cmath>
#include <stdexcept>

#include "a3/system_type.h"
#include "constraints/circle_constraint.h"
#include "constraints/rod_constraint.h"
#include "forces/gravity.h"
#include "forces/viscous_drag.h"
#include "linalg/unit_vector.h"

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
  const Eigen::Vector3d n = unitVector(p.normal);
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

namespace {
// The demonstrations' own effects: gravity and viscous drag (listed without "k": 0.1).
std::vector<SystemEffect> gravityAndDrag(double& gravity, double& drag) {
  return {gravityEffect(gravity), dragEffect(drag, 0.1)};
}

// Built without drift control: the scene's (SceneSpec::drift) applies to every rigid
// constraint, the system's own and those the scene lists.
template <class P, std::unique_ptr<MechanicalSystem> (*Make)(const P&)>
std::unique_ptr<ParticleSystem> buildWithoutDrift(const std::any& a) {
  P p = paramsOf<P>(a);
  p.drift = DriftControl{};
  return Make(p);
}
}  // namespace

const SystemType& beadSystemType() {
  static const SystemType type{
      "bead",
      "a particle on a circular wire (Witkin's bead)",
      typeid(BeadParams),
      [] { return std::any(BeadParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& p = paramsOf<BeadParams>(a);
        f.length("radius", p.radius);
        f.point("centre", p.centre);
        f.direction("normal", p.normal, "a non-zero normal");
        f.number("startAngle", p.startAngle);
        f.mass("mass", p.mass);
      },
      [](std::any& a) {
        auto& p = paramsOf<BeadParams>(a);
        return gravityAndDrag(p.gravity, p.drag);
      },
      buildWithoutDrift<BeadParams, makeBead>,
      [](const std::any&) { return 1L; },
      true,
      true,
  };
  return type;
}

const SystemType& rodPendulumSystemType() {
  static const SystemType type{
      "rod-pendulum",
      "a particle on a rigid rod from a fixed anchor",
      typeid(RodPendulumParams),
      [] { return std::any(RodPendulumParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& p = paramsOf<RodPendulumParams>(a);
        f.point("anchor", p.anchor);
        f.point("start", p.start);
        if (f.reading() && p.start == p.anchor) f.fail("start", "a point other than the anchor");
        f.mass("mass", p.mass);
      },
      [](std::any& a) {
        auto& p = paramsOf<RodPendulumParams>(a);
        return gravityAndDrag(p.gravity, p.drag);
      },
      buildWithoutDrift<RodPendulumParams, makeRodPendulum>,
      [](const std::any&) { return 2L; },
      true,
      true,
  };
  return type;
}

const SystemType& doublePendulumSystemType() {
  static const SystemType type{
      "double-pendulum",
      "two particles on two rigid rods (chaotic)",
      typeid(DoublePendulumParams),
      [] { return std::any(DoublePendulumParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& p = paramsOf<DoublePendulumParams>(a);
        f.point("anchor", p.anchor);
        f.length("length1", p.length1);
        f.length("length2", p.length2);
        f.mass("mass1", p.mass1);
        f.mass("mass2", p.mass2);
        f.number("angle1", p.angle1);
        f.number("angle2", p.angle2);
      },
      [](std::any& a) {
        auto& p = paramsOf<DoublePendulumParams>(a);
        return gravityAndDrag(p.gravity, p.drag);
      },
      buildWithoutDrift<DoublePendulumParams, makeDoublePendulum>,
      [](const std::any&) { return 3L; },
      true,
      true,
  };
  return type;
}

const SystemType& rodChainSystemType() {
  static const SystemType type{
      "rod-chain",
      "particles joined in a line by rigid rods, one end fixed",
      typeid(RodChainParams),
      [] { return std::any(RodChainParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& p = paramsOf<RodChainParams>(a);
        f.integer("links", p.links, 1, 10000);
        f.length("linkLength", p.linkLength);
        f.mass("mass", p.mass);
        f.point("anchor", p.anchor);
      },
      [](std::any& a) {
        auto& p = paramsOf<RodChainParams>(a);
        return gravityAndDrag(p.gravity, p.drag);
      },
      buildWithoutDrift<RodChainParams, makeRodChain>,
      [](const std::any& a) { return long(paramsOf<RodChainParams>(a).links) + 1; },
      true,
      true,
  };
  return type;
}

}  // namespace a3
