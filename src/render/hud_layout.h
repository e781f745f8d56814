#pragma once
// Where the HUD's parts go in a picture: boxes in font units that never overlap and never
// leave the picture, whatever its size and however long the texts are. No GL here.

#include <string>
#include <vector>

#include "hud.h"

namespace a3::render {

/// An axis-aligned box in font units, y down; empty when x1 <= x0 or y1 <= y0.
struct Box {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return !(x1 > x0 && y1 > y0); }
  bool overlaps(const Box& b) const {
    return !empty() && !b.empty() && x0 < b.x1 && b.x0 < x1 && y0 < b.y1 && b.y0 < y1;
  }
  bool inside(float w, float h) const { return x0 >= 0 && y0 >= 0 && x1 <= w && y1 <= h; }
};

/// The parts of a HUD laid out for a width × height picture: each part's lines (wrapped to
/// the picture's width) and its panel, in font units of `scale` pixels. A part without text,
/// or one that has no room left (the plot), has an empty box. The help overlay is laid out on
/// its own, over the rest, at a scale at which it fits (helpScale).
struct HudLayout {
  double scale = 1.0;
  float width = 0, height = 0;  ///< the picture in font units
  std::vector<std::string> status, messages, hint;
  Box statusBox, messagesBox, hintBox, plotBox;
  int alertLines = 0;  ///< the first lines of `messages` are the alert's, the rest the notice's
  double helpScale = 1.0;
  Box helpBox;  ///< in font units of helpScale
  int helpColumn = 0;
};

inline constexpr int kHudLineHeight = 10;  ///< stb_easy_font's glyphs are 7 units tall

/// Pixels per font unit: 1 on small pictures, growing with the picture (1.5 from 640 x 400, 2
/// from 1000 x 600, 3 from 1920 x 1080, 4 from 2560 x 1440, 5 from 3840 x 2160).
double hudFontScale(int width, int height);

/// The top-left status, the messages under it (the alert, then the notice), the hint along the
/// bottom, the plot in the top-right corner beside them or else in the bottom-right corner above
/// the hint where it fits, and the help centred.
HudLayout layoutHud(const HudText& hud, int width, int height);

}  // namespace a3::render
