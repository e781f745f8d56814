#pragma once
// Options about the picture that both front ends take (the shared physics options live in
// options.h): --wireframe | --smooth, --show-springs I, --springs KIND, --checker, --trail,
// --no-shadows, --no-aa, --no-panel, --overlay LIST.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "renderer.h"

namespace a3::app {

struct ViewOptions {
  bool wireframe = false;
  bool smooth = false;
  int showSprings = -1;            ///< particle whose springs are highlighted, or -1
  std::string showSpringsArg;      ///< --show-springs as given, read by checkViewOptions
  std::string springsArg = "all";  ///< --springs: all | structural | shear | flex
  unsigned springKinds = render::kAllSprings;  ///< set from springsArg by checkViewOptions
  bool checker = false;  ///< the cloth textured with a checker in its (u, v) coordinates
  bool trail = false;    ///< a trail behind one particle (always on for the simple system)
  bool noShadows = false;
  bool noAntialias = false;
  bool noPanel = false;    ///< the HUD's text over the scene instead of the panel beside it
  std::string overlayArg;  ///< --overlay as given: names separated by commas
  unsigned overlays = 0;   ///< the debug overlays (a3::Overlay bits), set by checkViewOptions

  /// The renderer's settings, with the reference floor for the scene's camera.
  render::DrawOptions drawOptions(const CameraSpec& camera) const;
};

void addViewOptions(CLI::App& app, ViewOptions& opts);

/// Checks the view options once the system is known (and sets showSprings and springKinds); a
/// one-line message when they are bad.
std::optional<std::string> checkViewOptions(ViewOptions& opts, int particleCount);

/// The next set of springs the wireframe shows (the window's `k` key): all, then structural,
/// shear and flex alone, then all again.
unsigned nextSpringKinds(unsigned kinds);
/// "all", "structural", "shear", "flex" (or "some").
std::string springKindsName(unsigned kinds);

/// The Overlay bits of a list such as "strain,contacts" (names strain, contacts, forces,
/// velocities, or all); throws BadArgument naming what is wrong and what is expected.
unsigned parseOverlays(const std::string& list);
/// The overlay the window's key k toggles (x strain, n contacts and normals, f forces,
/// v velocities), or 0.
unsigned overlayForKey(unsigned char k);
/// "strain", "contacts", "forces", "velocities": the name of one Overlay bit.
const char* overlayName(unsigned overlay);

}  // namespace a3::app
