#include "a3/scene_builder.h"

#include "a3/floor_collider.h"
#include "a3/mechanical_system.h"
#include "a3/simple_system.h"
#include "a3/sphere_collider.h"

namespace a3 {

namespace {

std::unique_ptr<ParticleSystem> makeSystem(const SystemParams& params) {
  return std::visit(
      [](const auto& p) -> std::unique_ptr<ParticleSystem> {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, SimpleParams>)
          return std::make_unique<SimpleSystem>(p.start);
        if constexpr (std::is_same_v<P, PendulumParams>) return std::make_unique<PendulumSystem>(p);
        if constexpr (std::is_same_v<P, ChainParams>) return std::make_unique<ChainSystem>(p);
        if constexpr (std::is_same_v<P, ClothParams>) return std::make_unique<ClothSystem>(p);
        if constexpr (std::is_same_v<P, JellyParams>) return std::make_unique<JellySystem>(p);
      },
      params);
}

}  // namespace

Scene buildScene(const SceneSpec& spec) {
  Scene scene;
  scene.system = makeSystem(spec.system);
  scene.camera = spec.camera;
  scene.solver = spec.solver;
  scene.stepSize = spec.stepSize;
  scene.spec = spec;
  auto* mech = dynamic_cast<MechanicalSystem*>(scene.system.get());
  if (!mech) {
    if (spec.wind || spec.sphere || spec.floor)
      throw std::invalid_argument("the " + systemType(spec.system) + " system takes no effects");
    return scene;
  }
  if (!spec.name.empty()) mech->rename(spec.name);
  if (spec.wind) mech->addEffect(std::make_unique<Wind>(*spec.wind, mech->surface()));
  if (spec.sphere)
    mech->addConstraint(std::make_unique<SphereCollider>(spec.sphere->center, spec.sphere->radius,
                                                         spec.sphere->thickness));
  if (spec.floor) mech->addConstraint(std::make_unique<FloorCollider>(spec.floor->height));
  // Start on the constraint set (a particle that begins inside the sphere is pushed out).
  scene.system->projectState();
  return scene;
}

bool toggleWind(ParticleSystem& system, const SceneSpec& spec) {
  auto* mech = dynamic_cast<MechanicalSystem*>(&system);
  if (!mech) return false;
  if (const Wind* wind = mech->find<Wind>()) {
    mech->removeEffect(wind);
    return false;
  }
  mech->addEffect(std::make_unique<Wind>(spec.wind.value_or(WindParams{}), mech->surface()));
  return true;
}

bool moveSphere(ParticleSystem& system, const Eigen::Vector3d& delta) {
  auto* mech = dynamic_cast<MechanicalSystem*>(&system);
  SphereCollider* sphere = mech ? mech->findConstraint<SphereCollider>() : nullptr;
  if (!sphere) return false;
  sphere->setCenter(sphere->center() + delta);
  return true;
}

}  // namespace a3
