#include "scene/scene_builder.h"

#include <string>

#include "a3/mechanical_system.h"
#include "constraints/drift_control.h"
#include "forces/wind.h"
#include "projections/sphere_collider.h"

namespace a3 {

Scene buildScene(const SceneSpec& spec) {
  Scene scene;
  scene.system = spec.system.type().build(spec.system.value());
  scene.camera = spec.camera;
  scene.solver = spec.solver;
  scene.stepSize = spec.stepSize;
  scene.spec = spec;
  auto* mech = dynamic_cast<MechanicalSystem*>(scene.system.get());
  if (!mech) {
    if (!spec.effects.empty() || !spec.constraints.empty())
      throw std::invalid_argument("the " + std::string(spec.system.typeName()) +
                                  " system takes no effects and no constraints");
    return scene;
  }
  if (!spec.name.empty()) mech->rename(spec.name);
  mech->swing() = Swing(spec.swing);
  for (const EffectSpec& effect : spec.effects) effect.type->apply(*mech, effect.params);
  // A constraint refuses what it cannot hold (a rod of length 0); the message says which.
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    const ConstraintSpec& c = spec.constraints[k];
    try {
      c.type->apply(*mech, c.params);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("constraints[" + std::to_string(k) + "] (" +
                                  std::string(c.type->name) + "): " + e.what());
    }
  }
  controlDrift(*mech, spec.drift);
  // Start on the constraint set (a particle that begins inside the sphere is pushed out).
  scene.system->projectState();
  // A scene that starts where a step counts as diverged is a bad scene: no step size can help.
  if (auto why = scene.system->findDivergence(scene.system->state()))
    throw std::invalid_argument("the scene starts where a run counts as diverged: " + *why +
                                "; expected particles within 1e6 of the origin, after the "
                                "colliders push them out, and springs within 10 times their "
                                "rest length");
  return scene;
}

bool toggleWind(ParticleSystem& system, const SceneSpec& spec) {
  auto* mech = dynamic_cast<MechanicalSystem*>(&system);
  if (!mech) return false;
  if (const Wind* wind = mech->find<Wind>()) {
    mech->removeEffect(wind);
    return false;
  }
  const WindParams* wind = spec.find<WindParams>();
  mech->addEffect(std::make_unique<Wind>(wind ? *wind : WindParams{}, mech->surface()));
  return true;
}

bool moveSphere(ParticleSystem& system, const Eigen::Vector3d& delta) {
  auto* mech = dynamic_cast<MechanicalSystem*>(&system);
  SphereCollider* sphere = mech ? mech->findProjection<SphereCollider>() : nullptr;
  if (!sphere) return false;
  sphere->setCenter(sphere->center() + delta);
  return true;
}

}  // namespace a3
