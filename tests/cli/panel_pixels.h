// Where the panel is in a picture: the share of a band of columns that has its background.

#pragma once

#include <cmath>
#include <cstdint>

#include "image.h"
#include "panel_layout.h"

namespace a3::test {

/// The share of the pixels in columns [x0, x1) that have the panel's background colour.
inline double panelShare(const render::Image& img, int x0, int x1) {
  std::uint8_t rgb[3];
  for (int c = 0; c < 3; ++c) rgb[c] = std::uint8_t(std::lround(app::kPanelBackground[c] * 255.0f));
  long hits = 0, all = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < x1 && x < img.width; ++x, ++all) {
      const std::uint8_t* p = &img.rgba[(std::size_t(y) * img.width + x) * 4];
      hits += p[0] == rgb[0] && p[1] == rgb[1] && p[2] == rgb[2];
    }
  return all ? double(hits) / double(all) : 0.0;
}

}  // namespace a3::test
