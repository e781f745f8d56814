#include "a3/pendulum_system.h"

#include "a3/gravity.h"
#include "a3/springs.h"
#include "a3/viscous_drag.h"

namespace a3 {

PendulumSystem::PendulumSystem(const PendulumParams& p) : MechanicalSystem("pendulum"), params_(p) {
  const int anchor = addParticle(p.anchor, p.mass);
  const int bob = addParticle(p.start, p.mass);
  pin(anchor);
  if (p.gravity != 0)
    addEffect(std::make_unique<Gravity>(masses(), Eigen::Vector3d(0, -p.gravity, 0)));
  if (p.drag > 0) addEffect(std::make_unique<ViscousDrag>(p.drag));
  auto springs = std::make_unique<Springs>();
  springs->add(anchor, bob, p.restLength, p.stiffness, SpringKind::kStructural);
  if (p.stiffness != 0) addEffect(std::move(springs));
  finalize();
}

}  // namespace a3
