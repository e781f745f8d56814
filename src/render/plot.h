#pragma once
// A small graph of quantities over the last seconds (the HUD's energy plot).

#include <string>
#include <utility>
#include <vector>

namespace a3::render {

struct PlotCurve {
  std::string label;  ///< e.g. "energy", drawn with the latest value and [min, max]
  std::string unit;   ///< e.g. "J"; may be empty
  std::vector<std::pair<double, double>> samples;  ///< (t, value), oldest first
  float rgb[3] = {1, 1, 1};
};

/// Draws the curves in the box (x0, y0)-(x0 + w, y0 + h) of the current pixel projection (y
/// down), over `seconds` of time ending at the latest sample. Each curve is scaled to its own
/// range, which its label states (a constant curve is a flat line in the middle), so a drift of
/// 0.1% shows as clearly as one of 50%: the numbers, not the slope, say how large it is.
void drawPlot(const std::vector<PlotCurve>& curves, double seconds, float x0, float y0, float w,
              float h);

/// The height drawPlot needs for curves.size() curves in a box of graph height h.
float plotHeight(std::size_t curves, float graphHeight);

}  // namespace a3::render
