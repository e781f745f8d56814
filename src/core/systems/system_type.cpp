#include "a3/system_type.h"

#include "systems/simple_system.h"

namespace a3 {

SystemParams::SystemParams() : SystemParams(SimpleParams{}) {}

SystemParams::SystemParams(const SystemType& type, std::any params)
    : type_(&type), value_(std::move(params)) {
  if (value_.type() != type.params)
    throw std::logic_error("parameters of the wrong type for the " + std::string(type.name) +
                           " system");
}

SystemEffect gravityEffect(double& g) {
  return {"gravity", g != 0, [&g] { g = 0; },
          [&g](SceneFields& f) {
            if (f.reading()) g = 9.8;
            f.number("g", g);
          }};
}

SystemEffect dragEffect(double& k, double defaultK) {
  return {"drag", k > 0, [&k] { k = 0; },
          [&k, defaultK](SceneFields& f) {
            if (f.reading()) k = defaultK;
            f.nonNegative("k", k);
          }};
}

}  // namespace a3
