#pragma once
// Options about the picture that both front ends take (the shared physics options live in
// options.h): --wireframe | --smooth, --show-springs I, --springs KIND, --checker, --trail,
// --no-shadows, --no-aa, --no-panel.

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
  bool noPanel = false;  ///< the HUD's text over the scene instead of the panel beside it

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

}  // namespace a3::app
