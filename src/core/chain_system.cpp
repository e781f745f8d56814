#include "a3/chain_system.h"

#include <stdexcept>

#include "a3/gravity.h"
#include "a3/springs.h"
#include "a3/viscous_drag.h"

namespace a3 {

ChainSystem::ChainSystem(const ChainParams& p) : MechanicalSystem("chain"), params_(p) {
  if (p.particles < 2) throw std::invalid_argument("a chain needs at least 2 particles");
  for (int k = 0; k < p.particles; ++k)
    addParticle(p.anchor + Eigen::Vector3d(k * p.restLength, 0, 0), p.mass);
  pin(0);
  if (p.gravity != 0)
    addEffect(std::make_unique<Gravity>(masses(), Eigen::Vector3d(0, -p.gravity, 0)));
  if (p.drag > 0) addEffect(std::make_unique<ViscousDrag>(p.drag));
  auto springs = std::make_unique<Springs>();
  for (int k = 0; k + 1 < p.particles; ++k)
    springs->add(k, k + 1, p.restLength, p.stiffness, SpringKind::kStructural);
  if (p.stiffness != 0) addEffect(std::move(springs));
  finalize();
}

}  // namespace a3
