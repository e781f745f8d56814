#include "view_options.h"

#include "arguments.h"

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
  app.add_option("--show-springs", opts.showSpringsArg,
                 "highlight the springs attached to particle I (0-based)");
}

std::optional<std::string> checkViewOptions(ViewOptions& opts, int particleCount) {
  if (opts.showSpringsArg.empty()) return std::nullopt;  // not given (parse refuses '')
  try {
    opts.showSprings =
        static_cast<int>(parseWhole("--show-springs", opts.showSpringsArg, 0, particleCount - 1,
                                    "a particle index of this system"));
  } catch (const BadArgument& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace a3::app
