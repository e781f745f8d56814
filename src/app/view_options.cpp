#include "view_options.h"

#include <algorithm>

#include "arguments.h"
#include "scene/printable.h"

namespace a3::app {

namespace {
struct NamedKinds {
  const char* name;
  unsigned kinds;
};
const NamedKinds kOverlays[] = {{"strain", kStrainOverlay},
                                {"contacts", kContactOverlay},
                                {"forces", kForceOverlay},
                                {"velocities", kVelocityOverlay}};
const NamedKinds kKinds[] = {{"all", render::kAllSprings},
                             {"structural", render::kStructuralSprings},
                             {"shear", render::kShearSprings},
                             {"flex", render::kFlexSprings}};
}  // namespace

render::DrawOptions ViewOptions::drawOptions(const CameraSpec& camera) const {
  render::DrawOptions d;
  d.wireframe = wireframe;
  d.highlight = showSprings;
  d.referenceFloor = render::referenceFloorFor(camera);
  d.springKinds = springKinds;
  d.checker = checker;
  d.shadows = !noShadows;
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
  app.add_option("--springs", opts.springsArg,
                 "the springs the wireframe shows: all (default), structural, shear or flex");
  app.add_flag("--checker", opts.checker,
               "texture the cloth with a checker in its (u, v) coordinates (shows stretch and "
               "shear)");
  app.add_flag("--trail", opts.trail,
               "draw the fading trail of one particle (the pendulum's bob, a cloth's free "
               "corner; always on for the simple system)");
  app.add_flag("--no-shadows", opts.noShadows, "draw no shadows on the floor");
  app.add_flag("--no-aa", opts.noAntialias, "no anti-aliasing (faster, staircase edges)");
  app.add_flag("--no-panel", opts.noPanel,
               "no panel beside the scene (the window: Tab shows it; --hud pictures: the status "
               "text over the scene instead)");
  app.add_option("--overlay", opts.overlayArg,
                 "debug overlays, separated by commas: strain (the cloth coloured by its "
                 "springs' stretch), contacts (collider contacts and normals), forces (the rigid "
                 "constraints' forces), velocities; or all");
}

std::optional<std::string> checkViewOptions(ViewOptions& opts, int particleCount) {
  bool known = false;
  for (const NamedKinds& k : kKinds)
    if (opts.springsArg == k.name) opts.springKinds = k.kinds, known = true;
  if (!known)
    return "--springs '" + printable(opts.springsArg, 40) +
           "': expected all, structural, shear or flex";
  try {
    opts.overlays = parseOverlays(opts.overlayArg);
    if (opts.showSpringsArg.empty()) return std::nullopt;  // not given (parse refuses '')
    opts.showSprings =
        static_cast<int>(parseWhole("--show-springs", opts.showSpringsArg, 0, particleCount - 1,
                                    "a particle index of this system"));
  } catch (const BadArgument& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

unsigned nextSpringKinds(unsigned kinds) {
  const std::size_t n = sizeof kKinds / sizeof kKinds[0];
  for (std::size_t k = 0; k < n; ++k)
    if (kKinds[k].kinds == kinds) return kKinds[(k + 1) % n].kinds;
  return render::kAllSprings;
}

unsigned parseOverlays(const std::string& list) {
  unsigned bits = 0;
  std::size_t from = 0;
  while (from < list.size()) {
    const std::size_t comma = std::min(list.find(',', from), list.size());
    const std::string name = list.substr(from, comma - from);
    from = comma + 1;
    bool known = name == "all";
    if (known) bits |= kStrainOverlay | kContactOverlay | kForceOverlay | kVelocityOverlay;
    for (const NamedKinds& k : kOverlays)
      if (name == k.name) bits |= k.kinds, known = true;
    if (!known)
      throw BadArgument("--overlay: '" + printable(name, 40) +
                        "' is not an overlay; expected strain, contacts, forces, velocities or "
                        "all, separated by commas");
  }
  return bits;
}

unsigned overlayForKey(unsigned char k) {
  switch (k) {
    case 'x':
      return kStrainOverlay;
    case 'n':
      return kContactOverlay;
    case 'f':
      return kForceOverlay;
    case 'v':
      return kVelocityOverlay;
    default:
      return 0;
  }
}

const char* overlayName(unsigned overlay) {
  for (const NamedKinds& k : kOverlays)
    if (k.kinds == overlay) return k.name;
  return "overlay";
}

std::string springKindsName(unsigned kinds) {
  for (const NamedKinds& k : kKinds)
    if (k.kinds == kinds) return k.name;
  return "some";
}

}  // namespace a3::app
