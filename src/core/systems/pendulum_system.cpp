#include "systems/pendulum_system.h"

#include "a3/system_type.h"
#include "forces/gravity.h"
#include "forces/springs.h"
#include "forces/viscous_drag.h"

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

const SystemType& pendulumSystemType() {
  static const SystemType type{
      "pendulum",
      "a particle on a spring",
      typeid(PendulumParams),
      [] { return std::any(PendulumParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& p = paramsOf<PendulumParams>(a);
        f.point("anchor", p.anchor);
        f.point("start", p.start);
        f.mass("mass", p.mass);
        f.nonNegative("restLength", p.restLength);
      },
      [](std::any& a) {
        auto& p = paramsOf<PendulumParams>(a);
        return std::vector<SystemEffect>{gravityEffect(p.gravity),
                                         dragEffect(p.drag, PendulumParams{}.drag),
                                         {"springs", p.stiffness != 0, [&p] { p.stiffness = 0; },
                                          [&p](SceneFields& f) {
                                            if (f.reading())
                                              p.stiffness = PendulumParams{}.stiffness;
                                            f.nonNegative("k", p.stiffness);
                                          }}};
      },
      [](const std::any& a) -> std::unique_ptr<ParticleSystem> {
        return std::make_unique<PendulumSystem>(paramsOf<PendulumParams>(a));
      },
      [](const std::any&) { return 2L; },
      true,
      false,
  };
  return type;
}

}  // namespace a3
