#pragma once
// Options about the picture that both front ends take (the shared physics options live in
// options.h): --wireframe | --smooth, --show-springs I.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "renderer.h"

namespace a3::app {

struct ViewOptions {
  bool wireframe = false;
  bool smooth = false;
  int showSprings = -1;        ///< particle whose springs are highlighted, or -1
  std::string showSpringsArg;  ///< --show-springs as given, read by checkViewOptions

  /// The renderer's settings, with the reference floor for the scene's camera.
  render::DrawOptions drawOptions(const CameraSpec& camera) const;
};

void addViewOptions(CLI::App& app, ViewOptions& opts);

/// Checks the view options once the system is known (and sets showSprings); a one-line
/// message when they are bad.
std::optional<std::string> checkViewOptions(ViewOptions& opts, int particleCount);

}  // namespace a3::app
