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

/// The widest of lines, in font units (0 when there are none).
int widest(const std::vector<std::string>& lines) {
  int wide = 0;
  for (const std::string& s : lines) wide = std::max(wide, widthOf(s));
  return wide;
}

/// Draws lines one under the other, the first at (x, y).
void drawLines(const std::vector<std::string>& lines, float x, float y) {
  for (std::size_t k = 0; k < lines.size(); ++k) drawLine(lines[k], x, y + float(kLineHeight * k));
}

/// Pixels per font unit. Glyphs are 7 units tall: larger on larger pictures, 1:1 on small ones.
double fontScale(int width, int height) {
  return width >= 1000 && height >= 600 ? 2.0 : width >= 640 && height >= 400 ? 1.5 : 1.0;
}

/// The status lines in the top-left corner, on a dark panel.
void drawStatus(const std::vector<std::string>& status) {
  if (status.empty()) return;
  drawPanel(0, 0, float(widest(status) + 8), float(4 + kLineHeight * int(status.size())));
  glColor3f(0.95f, 0.95f, 0.95f);
  drawLines(status, 4, 4);
}

/// The alert in red under the `statusLines` lines of the status.
void drawAlert(const std::string& alert, int statusLines, float w) {
  // Wrapped to the picture's width, so that the advice at its end is never cut off.
  const std::vector<std::string> lines = wrap(alert, std::max(40, int(w) - 8));
  const float y = float(6 + kLineHeight * statusLines);
  drawPanel(0, y - 2, float(widest(lines) + 8), y + float(kLineHeight * lines.size()));
  glColor3f(1.0f, 0.35f, 0.3f);
  drawLines(lines, 4, y);
}

/// The key hint along the bottom of a w × h picture; returns the top of its panel.
float drawHint(const std::string& hint, float w, float h) {
  // The key hint, wrapped to the picture's width: every key stays readable in a narrow window.
  const std::vector<std::string> lines = wrap(hint, std::max(40, int(w) - 8));
  const float top = h - float(kLineHeight * lines.size()) - 3;
  drawPanel(0, top, w, h);
  glColor3f(0.8f, 0.8f, 0.8f);
  drawLines(lines, 4, top + 2);
  return top;
}

/// The plot in the top-right corner, beside the status when there is room, else under it; left
/// out when it would be too narrow or reach down to `bottom`.
void drawCornerPlot(const HudText& hud, float w, float bottom) {
  const int statusWidth = widest(hud.status);
  const float pw = std::min(250.0f, w - 8), graph = 40;
  const float ph = plotHeight(hud.plot.size(), graph);
  const bool beside = w - pw - 4 > float(statusWidth + 12);
  const float y0 =
      beside ? 4.0f : float(10 + kLineHeight * int(hud.status.size()) + kLineHeight * 3);
  if (pw >= 120 && y0 + ph + 4 < bottom)
    drawPlot(hud.plot, hud.plotSeconds, w - pw - 4, y0, pw, ph);
}

/// Where the help's second column starts, in font units: after its widest key.
int helpColumn(const std::vector<std::string>& help) {
  int keyWidth = 0;
  for (const std::string& s : help) {
    const std::size_t tab = s.find('\t');
    if (tab == std::string::npos) continue;
    keyWidth = std::max(keyWidth, widthOf(s.substr(0, tab)));
  }
  return keyWidth + 10;
}

/// The help in two columns, centred in a w × h picture on an opaque panel.
void drawHelp(const std::vector<std::string>& help, float w, float h) {
  // "key\twhat it does": the second column starts after the widest key.
  const int column = helpColumn(help);
  int wide = 0;
  for (const std::string& s : help) {
    const std::size_t tab = s.find('\t');
    wide =
        std::max(wide, tab == std::string::npos ? widthOf(s) : column + widthOf(s.substr(tab + 1)));
  }
  const float boxW = float(wide + 24), boxH = float(kLineHeight * int(help.size()) + 20);
  const float x0 = std::max(0.0f, (w - boxW) / 2), y0 = std::max(0.0f, (h - boxH) / 2);
  // Opaque: the scene behind does not show through the text.
  drawPanel(x0, y0, x0 + boxW, y0 + boxH, 1.0f);
  glColor3f(1.0f, 1.0f, 0.75f);
  for (std::size_t k = 0; k < help.size(); ++k) {
    const std::string& s = help[k];
    const float y = y0 + 10 + float(kLineHeight * k);
    const std::size_t tab = s.find('\t');
    drawLine(s.substr(0, tab), x0 + 12, y);
    if (tab != std::string::npos) drawLine(s.substr(tab + 1), x0 + 12 + float(column), y);
  }
}

}  // namespace

void drawHud(const HudText& hud, int width, int height) {
  glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const double scale = fontScale(width, height);
  loadPixelProjection(width, height, scale);
  const float w = float(width / scale), h = float(height / scale);

  drawStatus(hud.status);
  if (!hud.alert.empty()) drawAlert(hud.alert, int(hud.status.size()), w);
  const float bottom = hud.hint.empty() ? h : drawHint(hud.hint, w, h);  // the top of the hint
  if (!hud.plot.empty()) drawCornerPlot(hud, w, bottom);
  if (!hud.help.empty()) drawHelp(hud.help, w, h);
  glPopAttrib();
}

}  // namespace a3::render
