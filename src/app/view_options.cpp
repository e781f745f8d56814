#include "view_options.h"

namespace a3::app {

render::DrawOptions ViewOptions::drawOptions(const CameraSpec& camera) const {
  render::DrawOptions d;
  d.wireframe = wireframe;
  d.highlight = showSprings;
  d.referenceFloor = render::referenceFloorFor(camera);
  return d;
}

void addViewOptions(CLI::App& app, ViewOptions& opts) {
  auto* wire = app.add_flag("--wireframe", opts.wireframe,
                            "draw springs (coloured by kind) and particles instead of the "
                            "shaded cloth");
  auto* smooth = app.add_flag("--smooth", opts.smooth, "draw the cloth smooth-shaded (default)");
  wire->excludes(smooth);
  app.add_option("--show-springs", opts.showSprings,
                 "highlight the springs attached to particle I (0-based)");
}

std::optional<std::string> checkViewOptions(const ViewOptions& opts, int particleCount) {
  if (opts.showSprings < -1 || opts.showSprings >= particleCount)
    return "--show-springs " + std::to_string(opts.showSprings) +
           " is not a particle of this system; expected 0 to " + std::to_string(particleCount - 1);
  return std::nullopt;
}

}  // namespace a3::app
