#include "hud.h"

#include <GL/gl.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hud_layout.h"
#include "hud_text.h"
#include "plot.h"

namespace a3::render {

namespace {

/// Pixels × 2 from the top-left corner to clip space: glOrtho(0, w, h, 0, -1, 1).
void loadPixelProjection(int width, int height, double scale) {
  GLdouble m[16] = {0};
  m[0] = 2.0 * scale / width;
  m[5] = -2.0 * scale / height;
  m[10] = -1.0;
  m[12] = -1.0;
  m[13] = 1.0;
  m[15] = 1.0;
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(m);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

/// A dark box behind text, in font units: translucent, or opaque (the help).
void drawPanel(float x0, float y0, float x1, float y1, float alpha = 0.55f) {
  glColor4f(0.0f, 0.0f, 0.0f, alpha);
  glBegin(GL_QUADS);
  glVertex2f(x0, y0);
  glVertex2f(x1, y0);
  glVertex2f(x1, y1);
  glVertex2f(x0, y1);
  glEnd();
}

/// Draws lines one under the other, the first at (x, y).
void drawLines(const std::vector<std::string>& lines, float x, float y, std::size_t from = 0,
               std::size_t to = std::string::npos) {
  to = std::min(to, lines.size());
  for (std::size_t k = from; k < to; ++k)
    hudLine(lines[k], x, y + float(kHudLineHeight * (k - from)));
}

/// The help in two columns on an opaque panel, at the layout's help scale.
void drawHelp(const std::vector<std::string>& help, const HudLayout& l, int width, int height) {
  loadPixelProjection(width, height, l.helpScale);
  const Box& b = l.helpBox;
  // Opaque: the scene behind does not show through the text.
  drawPanel(b.x0, b.y0, b.x1, b.y1, 1.0f);
  glColor3f(1.0f, 1.0f, 0.75f);
  for (std::size_t k = 0; k < help.size(); ++k) {
    const std::string& s = help[k];
    const float y = b.y0 + 10 + float(kHudLineHeight * k);
    const std::size_t tab = s.find('\t');
    hudLine(s.substr(0, tab), b.x0 + 12, y);
    if (tab != std::string::npos) hudLine(s.substr(tab + 1), b.x0 + 12 + float(l.helpColumn), y);
  }
}

}  // namespace

void drawHud(const HudText& hud, int width, int height) {
  const HudLayout l = layoutHud(hud, width, height);
  glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  loadPixelProjection(width, height, l.scale);
  const float pad = 4;
  if (!l.statusBox.empty()) {
    drawPanel(l.statusBox.x0, l.statusBox.y0, l.statusBox.x1, l.statusBox.y1);
    glColor3f(0.95f, 0.95f, 0.95f);
    drawLines(l.status, pad, l.statusBox.y0 + pad);
  }
  if (!l.messagesBox.empty()) {
    const Box& b = l.messagesBox;
    drawPanel(b.x0, b.y0, b.x1, b.y1);
    const std::size_t alert = std::size_t(l.alertLines);
    glColor3f(1.0f, 0.35f, 0.3f);  // the alert in red
    drawLines(l.messages, pad, b.y0 + pad / 2, 0, alert);
    glColor3f(1.0f, 0.9f, 0.55f);  // a notice in amber
    drawLines(l.messages, pad, b.y0 + pad / 2 + float(kHudLineHeight * alert), alert);
  }
  if (!l.hintBox.empty()) {
    drawPanel(l.hintBox.x0, l.hintBox.y0, l.hintBox.x1, l.hintBox.y1);
    glColor3f(0.8f, 0.8f, 0.8f);
    drawLines(l.hint, pad, l.hintBox.y0 + 2);
  }
  if (!l.plotBox.empty())
    drawPlot(hud.plot, hud.plotSeconds, l.plotBox.x0, l.plotBox.y0, l.plotBox.x1 - l.plotBox.x0,
             l.plotBox.y1 - l.plotBox.y0);
  if (!hud.help.empty()) drawHelp(hud.help, l, width, height);
  glPopAttrib();
}

}  // namespace a3::render
