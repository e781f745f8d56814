#pragma once
// The demonstrations of rigid constraints (constraints/rigid_constraints.h): Witkin's bead on a
// wire, a pendulum on a rod, a double pendulum, a chain of rods. Each is a MechanicalSystem whose
// geometry() shows the rods (segments of kind kOther) and the wire (Geometry::guides).

#include <memory>

#include "a3/mechanical_system.h"
#include "constraints/drift_control.h"

namespace a3 {

struct SystemType;

/// Gravity pulls along -y in every system here.

struct BeadParams {
  double radius = 1.0;
  Eigen::Vector3d centre = Eigen::Vector3d(0, 1, 0);
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< of the wire's plane (vertical: ⟂ y)
  /// θ of the start, from the wire's lowest point, towards n × (down): π/2 is level with the
  /// centre (on +x for the default plane). The bead starts at rest.
  double startAngle = 1.5707963267948966;
  double mass = 1.0;
  double gravity = 9.8;
  double drag = 0.0;  ///< viscous, F = -k v
  DriftControl drift{0.0, 0.0, true};
};

/// One particle on a circular wire: a CircleConstraint (two rows). Throws
/// std::invalid_argument on a radius, mass or normal the constraint refuses.
std::unique_ptr<MechanicalSystem> makeBead(const BeadParams& p = {});
/// Where the bead of p is at angle θ: c + R (cos θ e_down + sin θ n × e_down), e_down the unit
/// downward direction in the wire's plane (any unit vector of the plane when it is level).
Eigen::Vector3d beadPosition(const BeadParams& p, double angle);

struct RodPendulumParams {
  Eigen::Vector3d anchor = Eigen::Vector3d(0, 1, 0);
  Eigen::Vector3d start = Eigen::Vector3d(1, 1, 0);  ///< the rod's length is |start - anchor|
  double mass = 1.0;
  double gravity = 9.8;
  double drag = 0.1;
  DriftControl drift{0.0, 0.0, true};
};

/// The spring pendulum's rigid twin: particle 0 the pinned anchor, particle 1 the bob, one
/// RodConstraint between them.
std::unique_ptr<MechanicalSystem> makeRodPendulum(const RodPendulumParams& p = {});

struct DoublePendulumParams {
  Eigen::Vector3d anchor = Eigen::Vector3d(0, 1, 0);
  double length1 = 1.0, length2 = 1.0;
  double mass1 = 1.0, mass2 = 1.0;
  /// Angles from the downward vertical in the xy plane: bob k at
  /// x_{k-1} + L_k (sin θ_k, -cos θ_k, 0). Both start at rest, level with the anchor.
  double angle1 = 1.5707963267948966, angle2 = 1.5707963267948966;
  double gravity = 9.8;
  double drag = 0.0;
  DriftControl drift{0.0, 0.0, true};
};

/// Two rods: particle 0 the pinned anchor, 1 and 2 the bobs. Chaotic at large angles.
std::unique_ptr<MechanicalSystem> makeDoublePendulum(const DoublePendulumParams& p = {});

struct RodChainParams {
  /// Rods (and free particles). The assignment's chain (four particles, the first fixed) has
  /// 3; rope() has 30.
  int links = 3;
  double linkLength = 0.5;
  double mass = 0.5;  ///< per particle
  double gravity = 9.8;
  double drag = 0.1;
  Eigen::Vector3d anchor = Eigen::Vector3d(0, 1, 0);
  DriftControl drift{0.0, 0.0, true};

  /// 30 links of 0.05 (the chain's 1.5 m), the mass and drag per particle scaled with them.
  static RodChainParams rope();
};

/// The spring chain's rigid twin: particles 0 … links in a line from the anchor along +x,
/// particle 0 pinned, rods between neighbours; it starts horizontal and falls.
std::unique_ptr<MechanicalSystem> makeRodChain(const RodChainParams& p = {});

/// How scene files spell them (a3/system_type.h): "bead", "rod-pendulum", "double-pendulum",
/// "rod-chain".
const SystemType& beadSystemType();
const SystemType& rodPendulumSystemType();
const SystemType& doublePendulumSystemType();
const SystemType& rodChainSystemType();

}  // namespace a3
