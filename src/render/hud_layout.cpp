#include "hud_layout.h"

#include <algorithm>

#include "hud_text.h"
#include "plot.h"

namespace a3::render {

namespace {

constexpr float kPad = 4;             // text inside its panel
constexpr float kGap = 4;             // between panels
constexpr float kPlotWidth = 250;     // the plot's width where there is room
constexpr float kMinPlotWidth = 160;  // its labels' width
constexpr float kGraphHeight = 40;

/// Splits text at spaces into lines no wider than `limit` font units (a word wider than that is
/// cut, so that no line runs off the picture).
std::vector<std::string> wrap(const std::string& text, int limit) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t at = 0;
  auto push = [&](std::string word) {
    // A word too wide for a line of its own is cut into pieces that fit.
    while (hudWidth(word) > limit && word.size() > 1) {
      std::size_t n = word.size() - 1;
      while (n > 1 && hudWidth(word.substr(0, n)) > limit) --n;
      lines.push_back(word.substr(0, n));
      word = word.substr(n);
    }
    line = word;
  };
  while (at < text.size()) {
    const std::size_t space = text.find(' ', at);
    const std::string word = text.substr(at, space == std::string::npos ? space : space - at);
    at = space == std::string::npos ? text.size() : space + 1;
    const std::string longer = line.empty() ? word : line + " " + word;
    if (hudWidth(longer) <= limit) {
      line = longer;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
    push(word);
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

int widest(const std::vector<std::string>& lines) {
  int wide = 0;
  for (const std::string& s : lines) wide = std::max(wide, hudWidth(s));
  return wide;
}

/// The panel of `lines` with its top-left corner at (x, y); empty without lines.
Box panel(const std::vector<std::string>& lines, float x, float y) {
  if (lines.empty()) return {};
  return {x, y, x + float(widest(lines)) + 2 * kPad,
          y + float(kHudLineHeight * int(lines.size())) + kPad};
}

/// The help's two columns: where the second starts, and the box's size at scale 1.
void layoutHelp(const std::vector<std::string>& help, int width, int height, HudLayout& out) {
  if (help.empty()) return;
  int keyWidth = 0;
  for (const std::string& s : help) {
    const std::size_t tab = s.find('\t');
    if (tab != std::string::npos) keyWidth = std::max(keyWidth, hudWidth(s.substr(0, tab)));
  }
  out.helpColumn = keyWidth + 10;
  int wide = 0;
  for (const std::string& s : help) {
    const std::size_t tab = s.find('\t');
    wide = std::max(wide, tab == std::string::npos ? hudWidth(s)
                                                   : out.helpColumn + hudWidth(s.substr(tab + 1)));
  }
  const float boxW = float(wide + 24), boxH = float(kHudLineHeight * int(help.size()) + 20);
  // The HUD's scale, or less (to half a pixel per unit) where the help would not fit.
  double scale = out.scale;
  while (scale > 0.5 && (boxW * scale > width || boxH * scale > height)) scale -= 0.25;
  out.helpScale = scale;
  const float w = float(width / scale), h = float(height / scale);
  const float x0 = std::max(0.0f, (w - boxW) / 2), y0 = std::max(0.0f, (h - boxH) / 2);
  out.helpBox = {x0, y0, std::min(w, x0 + boxW), std::min(h, y0 + boxH)};
}

}  // namespace

double hudFontScale(int width, int height) {
  const struct {
    int w, h;
    double scale;
  } steps[] = {
      {3840, 2160, 5.0}, {2560, 1440, 4.0}, {1920, 1080, 3.0}, {1000, 600, 2.0}, {640, 400, 1.5}};
  for (const auto& s : steps)
    if (width >= s.w && height >= s.h) return s.scale;
  return 1.0;
}

HudLayout layoutHud(const HudText& hud, int width, int height) {
  HudLayout out;
  out.scale = hudFontScale(width, height);
  const float w = out.width = float(width / out.scale);
  const float h = out.height = float(height / out.scale);
  const int limit = std::max(1, int(w - 2 * kPad));

  // The hint along the bottom, then the status and the messages from the top down, each cut
  // where it would reach the part below it.
  out.hint = wrap(hud.hint, limit);
  const float hintRows = std::min(float(out.hint.size()), (h - kPad) / kHudLineHeight);
  out.hint.resize(std::size_t(std::max(0.0f, hintRows)));
  const float hintTop = out.hint.empty() ? h : h - float(kHudLineHeight * out.hint.size()) - kPad;
  if (!out.hint.empty()) out.hintBox = {0, hintTop, w, h};

  auto fitAbove = [&](std::vector<std::string>& lines, float top, float bottom) {
    const int rows = int((bottom - top - kPad) / kHudLineHeight);
    if (int(lines.size()) > rows) lines.resize(std::size_t(std::max(0, rows)));
  };
  for (const std::string& s : hud.status)
    for (const std::string& line : wrap(s, limit)) out.status.push_back(line);
  fitAbove(out.status, 0, hintTop);
  out.statusBox = panel(out.status, 0, 0);
  const float messagesTop = out.statusBox.empty() ? 0 : out.statusBox.y1 + 1;
  out.messages = wrap(hud.alert, limit);
  out.alertLines = int(out.messages.size());
  for (const std::string& line : wrap(hud.notice, limit)) out.messages.push_back(line);
  fitAbove(out.messages, messagesTop, hintTop - kGap);
  out.alertLines = std::min(out.alertLines, int(out.messages.size()));
  out.messagesBox = panel(out.messages, 0, messagesTop);

  // The plot: in the top-right corner beside the status and the messages where the space to
  // their right holds it, else in the bottom-right corner above the hint (over the floor
  // rather than over the scene's middle, where its subject is), else not at all.
  if (!hud.plot.empty()) {
    const float ph = plotHeight(hud.plot.size(), kGraphHeight);
    const float left = std::max(out.statusBox.x1, out.messagesBox.x1) + kGap;
    const float beside = std::min(kPlotWidth, w - kGap - left);
    const float pw = std::min(kPlotWidth, w - 2 * kGap);
    const Box low = {w - kGap - pw, hintTop - kGap - ph, w - kGap, hintTop - kGap};
    if (beside >= kMinPlotWidth && kGap + ph <= hintTop - kGap)
      out.plotBox = {w - kGap - beside, kGap, w - kGap, kGap + ph};
    else if (pw >= kMinPlotWidth && low.y0 >= 0 && !low.overlaps(out.statusBox) &&
             !low.overlaps(out.messagesBox))
      out.plotBox = low;
  }
  layoutHelp(hud.help, width, height, out);
  return out;
}

}  // namespace a3::render
