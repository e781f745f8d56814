// The umbrella API's scenes (a3/a3.h): a scene, built, with its own solver and step size.

#include <stdexcept>

#include "a3/a3.h"
#include "scene/did_you_mean.h"
#include "scene/printable.h"
#include "scene/scene_builder.h"
#include "scene/scene_json.h"

namespace a3 {

namespace {
Simulation simulate(const SceneSpec& spec) {
  Scene scene = buildScene(spec);
  const StepperInfo* info = findStepper(scene.solver);
  if (!info) throw std::invalid_argument("scene '" + spec.name + "' names no known solver");
  std::unique_ptr<TimeStepper> stepper = info->make();
  StepperOptions options;
  options.preconditioner = spec.preconditioner;
  stepper->configure(options);
  return Simulation(std::move(scene.system), std::move(stepper), scene.stepSize);
}
}  // namespace

std::vector<std::string_view> builtInScenes() {
  std::vector<std::string_view> names;
  for (const SceneInfo& s : scenes()) names.push_back(s.name);
  return names;
}

Simulation builtInScene(std::string_view name) {
  const SceneInfo* scene = findScene(name);
  if (!scene)
    throw std::invalid_argument("no built-in scene '" + printable(name, 40) + "'" +
                                didYouMean(name, builtInScenes()) + "; expected one of " +
                                sceneNames());
  return simulate(scene->spec(SceneOptions{}));
}

Simulation loadScene(const std::string& path) { return simulate(loadSceneFile(path)); }

}  // namespace a3
