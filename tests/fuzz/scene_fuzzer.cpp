// libFuzzer target for the scene parser and printer: any bytes give a scene or a SceneError,
// never a crash; a parsed scene prints to JSON that parses back to the same scene (its strings
// byte for byte) and prints again to the same text; small scenes run.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "a3/stepper_registry.h"
#include "scene/scene_builder.h"
#include "scene/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  a3::SceneSpec spec;
  try {
    spec = a3::parseScene(text, "fuzz.json");
  } catch (const a3::SceneError&) {
    return 0;  // rejected with a message: fine
  }
  const std::string printed = a3::sceneToJson(spec);
  try {
    const a3::SceneSpec back = a3::parseScene(printed, "printed.json");
    if (back.name != spec.name || back.description != spec.description) std::abort();
    if (a3::sceneToJson(back) != printed) std::abort();
  } catch (const a3::SceneError&) {
    std::abort();  // what we print must read back
  }
  // Stepped only up to 1,000 particles: this build runs some 50 times slower than a release
  // one, and a larger cloth that blows up at once under RK4 (a 51 x 51 drape of triangles, kept
  // in regressions/) spends the fuzzer's timeout in its self-collision's budget alone
  // (a3/self_collision.h, Stats::overloaded; tested in
  // tests/core/projections/self_collision_test.cpp).
  if (spec.system.type().particles(spec.system.value()) > 1000) return 0;
  try {
    a3::Scene scene = a3::buildScene(spec);
    auto rk4 = a3::findStepper('r')->make();
    for (int k = 0; k < 3; ++k) {
      rk4->takeStep(*scene.system, 1e-3);
      scene.system->projectState();
    }
  } catch (const std::invalid_argument&) {
    // parameters the parser accepts but a builder refuses (reported as exit 2 by the CLI)
  }
  return 0;
}
