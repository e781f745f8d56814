#include "systems/chain_system.h"

#include <stdexcept>

#include "a3/system_type.h"
#include "forces/gravity.h"
#include "forces/springs.h"
#include "forces/viscous_drag.h"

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

const SystemType& chainSystemType() {
  static const SystemType type{
      "chain",
      "particles joined in a line by springs",
      typeid(ChainParams),
      [] { return std::any(ChainParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& p = paramsOf<ChainParams>(a);
        f.integer("particles", p.particles, 2, 10000);
        f.point("anchor", p.anchor);
        f.mass("mass", p.mass);
        f.length("restLength", p.restLength);
      },
      [](std::any& a) {
        auto& p = paramsOf<ChainParams>(a);
        return std::vector<SystemEffect>{gravityEffect(p.gravity),
                                         dragEffect(p.drag, ChainParams{}.drag),
                                         {"springs", p.stiffness != 0, [&p] { p.stiffness = 0; },
                                          [&p](SceneFields& f) {
                                            if (f.reading()) p.stiffness = ChainParams{}.stiffness;
                                            f.nonNegative("k", p.stiffness);
                                          }}};
      },
      [](const std::any& a) -> std::unique_ptr<ParticleSystem> {
        return std::make_unique<ChainSystem>(paramsOf<ChainParams>(a));
      },
      [](const std::any& a) { return long(paramsOf<ChainParams>(a).particles); },
      true,
      false,
  };
  return type;
}

}  // namespace a3
