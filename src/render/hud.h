#pragma once
// Text over the picture (stb_easy_font): status lines, an alert, a key hint (wrapped to the
// width), a help overlay, and a plot of the energy over the last seconds.

#include <string>
#include <vector>

#include "plot.h"

namespace a3::render {

/// What the HUD says; the front end writes it, the renderer only lays it out.
struct HudText {
  std::vector<std::string> status;  ///< top-left, one per line
  std::string alert;                ///< red, under the status (divergence, warnings); may be empty
  std::string notice;               ///< a routine notice (solver switched, wind on), under it
  std::string hint;                 ///< bottom line (the keys)
  std::vector<std::string> help;    ///< centred opaque overlay when not empty
  std::vector<PlotCurve> plot;      ///< top-right graph when not empty
  double plotSeconds = 10.0;        ///< the time the plot spans
};

/// Draws text in pixel coordinates over whatever is in the framebuffer.
void drawHud(const HudText& text, int width, int height);

}  // namespace a3::render
