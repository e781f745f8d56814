#include "hud.h"

#include <GL/gl.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hud_text.h"
#include "plot.h"

namespace a3::render {

namespace {

constexpr int kLineHeight = 10;  // stb_easy_font's glyphs are 7 units tall at scale 1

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

void drawLine(const std::string& line, float x, float y) { hudLine(line, x, y); }
int widthOf(const std::string& line) { return hudWidth(line); }

/// Splits text at spaces into lines no wider than `limit` font units (a word wider than that
/// stands on a line of its own).
std::vector<std::string> wrap(const std::string& text, int limit) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t space = text.find(' ', at);
    const std::string word = text.substr(at, space == std::string::npos ? space : space - at);
    at = space == std::string::npos ? text.size() : space + 1;
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && widthOf(longer) > limit) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

void drawHud(const HudText& hud, int width, int height) {
  glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  // Glyphs are 7 units tall: larger on larger pictures, 1:1 on small ones.
  const double scale = width >= 1000 && height >= 600  ? 2.0
                       : width >= 640 && height >= 400 ? 1.5
                                                       : 1.0;
  loadPixelProjection(width, height, scale);
  const float w = float(width / scale), h = float(height / scale);

  std::vector<std::string> top = hud.status;
  if (!top.empty()) {
    int wide = 0;
    for (const std::string& s : top) wide = std::max(wide, widthOf(s));
    drawPanel(0, 0, float(wide + 8), float(4 + kLineHeight * int(top.size())));
    glColor3f(0.95f, 0.95f, 0.95f);
    for (std::size_t k = 0; k < top.size(); ++k) drawLine(top[k], 4, float(4 + kLineHeight * k));
  }
  if (!hud.alert.empty()) {
    // Wrapped to the picture's width, so that the advice at its end is never cut off.
    const std::vector<std::string> lines = wrap(hud.alert, std::max(40, int(w) - 8));
    const float y = float(6 + kLineHeight * int(top.size()));
    int wide = 0;
    for (const std::string& s : lines) wide = std::max(wide, widthOf(s));
    drawPanel(0, y - 2, float(wide + 8), y + float(kLineHeight * lines.size()));
    glColor3f(1.0f, 0.35f, 0.3f);
    for (std::size_t k = 0; k < lines.size(); ++k)
      drawLine(lines[k], 4, y + float(kLineHeight * k));
  }
  // The key hint, wrapped to the picture's width: every key stays readable in a narrow window.
  float bottom = h;  // the top of the hint
  if (!hud.hint.empty()) {
    const std::vector<std::string> lines = wrap(hud.hint, std::max(40, int(w) - 8));
    const float top = h - float(kLineHeight * lines.size()) - 3;
    drawPanel(0, top, w, h);
    glColor3f(0.8f, 0.8f, 0.8f);
    for (std::size_t k = 0; k < lines.size(); ++k)
      drawLine(lines[k], 4, top + 2 + float(kLineHeight * k));
    bottom = top;
  }
  // The plot in the top-right corner, beside the status when there is room, else under it.
  if (!hud.plot.empty()) {
    int statusWidth = 0;
    for (const std::string& line : top) statusWidth = std::max(statusWidth, widthOf(line));
    const float pw = std::min(250.0f, w - 8), graph = 40;
    const float ph = plotHeight(hud.plot.size(), graph);
    const bool beside = w - pw - 4 > float(statusWidth + 12);
    const float y0 = beside ? 4.0f : float(10 + kLineHeight * int(top.size()) + kLineHeight * 3);
    if (pw >= 120 && y0 + ph + 4 < bottom)
      drawPlot(hud.plot, hud.plotSeconds, w - pw - 4, y0, pw, ph);
  }
  if (!hud.help.empty()) {
    // "key\twhat it does": the second column starts after the widest key.
    int keyWidth = 0, wide = 0;
    for (const std::string& s : hud.help) {
      const std::size_t tab = s.find('\t');
      if (tab == std::string::npos) continue;
      keyWidth = std::max(keyWidth, widthOf(s.substr(0, tab)));
    }
    const int column = keyWidth + 10;
    for (const std::string& s : hud.help) {
      const std::size_t tab = s.find('\t');
      wide = std::max(wide,
                      tab == std::string::npos ? widthOf(s) : column + widthOf(s.substr(tab + 1)));
    }
    const float boxW = float(wide + 24), boxH = float(kLineHeight * int(hud.help.size()) + 20);
    const float x0 = std::max(0.0f, (w - boxW) / 2), y0 = std::max(0.0f, (h - boxH) / 2);
    // Opaque: the scene behind does not show through the text.
    drawPanel(x0, y0, x0 + boxW, y0 + boxH, 1.0f);
    glColor3f(1.0f, 1.0f, 0.75f);
    for (std::size_t k = 0; k < hud.help.size(); ++k) {
      const std::string& s = hud.help[k];
      const float y = y0 + 10 + float(kLineHeight * k);
      const std::size_t tab = s.find('\t');
      drawLine(s.substr(0, tab), x0 + 12, y);
      if (tab != std::string::npos) drawLine(s.substr(tab + 1), x0 + 12 + float(column), y);
    }
  }
  glPopAttrib();
}

}  // namespace a3::render
