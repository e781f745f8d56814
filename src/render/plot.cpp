#include "plot.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hud_text.h"

namespace a3::render {

namespace {
constexpr float kLabelHeight = 10;  // one line of stb_easy_font text
}

float plotHeight(std::size_t curves, float graphHeight) {
  return graphHeight + kLabelHeight * float(curves) + 6;
}

void drawPlot(const std::vector<PlotCurve>& curves, double seconds, float x0, float y0, float w,
              float h) {
  const float graphTop = y0 + kLabelHeight * float(curves.size()) + 4;
  const float graphBottom = y0 + h - 2;
  // Background and frame.
  glColor4f(0.0f, 0.0f, 0.0f, 0.7f);
  glBegin(GL_QUADS);
  glVertex2f(x0, y0);
  glVertex2f(x0 + w, y0);
  glVertex2f(x0 + w, y0 + h);
  glVertex2f(x0, y0 + h);
  glEnd();
  glColor4f(0.5f, 0.5f, 0.5f, 0.8f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(x0 + 2, graphTop);
  glVertex2f(x0 + w - 2, graphTop);
  glVertex2f(x0 + w - 2, graphBottom);
  glVertex2f(x0 + 2, graphBottom);
  glEnd();

  double tEnd = 0;
  for (const PlotCurve& c : curves)
    if (!c.samples.empty()) tEnd = std::max(tEnd, c.samples.back().first);
  const double tStart = tEnd - seconds;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const PlotCurve& c = curves[k];
    if (c.samples.empty()) continue;
    double lo = c.samples.front().second, hi = lo;
    for (const auto& s : c.samples) lo = std::min(lo, s.second), hi = std::max(hi, s.second);
    // A range of at least 1e-9 of the value (and 1e-12): round-off is not drawn as a drift.
    const double pad = std::max({1e-12, 1e-9 * std::abs(hi), 0.05 * (hi - lo)});
    const double bottom = lo - pad, top = hi + pad;
    char label[160];
    std::snprintf(label, sizeof label, "%s %.5g%s%s  [%.4g, %.4g]", c.label.c_str(),
                  c.samples.back().second, c.unit.empty() ? "" : " ", c.unit.c_str(), lo, hi);
    glColor3fv(c.rgb);
    hudLine(label, x0 + 4, y0 + 2 + kLabelHeight * float(k));
    glLineWidth(1.5f);
    glBegin(GL_LINE_STRIP);
    for (const auto& s : c.samples) {
      const float x = x0 + 2 + float((s.first - tStart) / seconds) * (w - 4);
      const float y =
          graphBottom - float((s.second - bottom) / (top - bottom)) * (graphBottom - graphTop);
      glVertex2f(std::max(x, x0 + 2), y);
    }
    glEnd();
    glLineWidth(1.0f);
  }
}

}  // namespace a3::render
