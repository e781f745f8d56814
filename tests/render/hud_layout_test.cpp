// The HUD's layout: at every picture size from 320 x 240 to 3840 x 2160, with the longest texts
// the programs show, its parts stay inside the picture and never overlap, and the message
// (the divergence and its advice) is shown whole.

#include "hud_layout.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hud_text.h"

namespace a3::render {
namespace {

HudText longest() {
  HudText t;
  t.status = {
      "system cloth-provot   solver i (ImplicitEuler) preconditioner=block-jacobi   "
      "h 0.0333333",
      "t 12.533 s   energy 1.2345e+03 J   step 376   CG 57 iterations",
      "swing on   wind on   62 fps   physics 0.57 ms   drawing 35.2 ms   behind"};
  t.alert =
      "diverged at step 20 (t = 1 s): a state entry reached 1.12e+06 (bound 1e+06); try a "
      "smaller step than h = 0.05 or a more stable solver (scene cloth, solver e); on cloth, e "
      "is stable up to h = 0.018; the scene's own solver r holds at h = 0.01  (press r to reset)";
  t.notice =
      "solver e (Euler) at h = 0.05: solver e (Euler) at h = 0.05 explodes on cloth "
      "(stable up to h = 0.018), expect a blow-up";
  t.hint =
      "h help  t next system  1-6 solver  [ ] step  s swing  d wind  w wireframe  "
      "k springs  c checker  l trail  e plot  r reset  space pause";
  t.plot = {PlotCurve{}, PlotCurve{}};
  return t;
}

std::string joined(const std::vector<std::string>& lines, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t k = from; k < to; ++k) out += (out.empty() ? "" : " ") + lines[k];
  return out;
}

struct Size {
  int w, h;
};
class HudAtSize : public ::testing::TestWithParam<Size> {};

TEST_P(HudAtSize, PartsStayInsideAndNeverOverlap) {
  const Size s = GetParam();
  for (const bool withPlot : {true, false}) {
    HudText text = longest();
    if (!withPlot) text.plot.clear();
    const HudLayout l = layoutHud(text, s.w, s.h);
    const std::vector<Box> parts = {l.statusBox, l.messagesBox, l.hintBox, l.plotBox};
    for (std::size_t a = 0; a < parts.size(); ++a) {
      EXPECT_TRUE(parts[a].empty() || parts[a].inside(l.width, l.height)) << "part " << a;
      for (std::size_t b = a + 1; b < parts.size(); ++b)
        EXPECT_FALSE(parts[a].overlaps(parts[b])) << "parts " << a << " and " << b;
    }
    for (const auto* lines : {&l.status, &l.messages, &l.hint})
      for (const std::string& line : *lines) EXPECT_LE(hudWidth(line) + 8, l.width) << line;
    if (s.w >= 640 && s.h >= 480) {
      // Nothing of the message is cut, and the plot has found a place.
      EXPECT_EQ(joined(l.messages, 0, std::size_t(l.alertLines)), text.alert);
      EXPECT_EQ(joined(l.messages, std::size_t(l.alertLines), l.messages.size()), text.notice);
      EXPECT_GE(l.status.size(), 3u);
      if (withPlot) {
        EXPECT_FALSE(l.plotBox.empty());
      }
    }
  }
}

TEST_P(HudAtSize, TheHelpFitsThePicture) {
  HudText text;
  text.help = {"keys", "  t\tnext system (every registered scene, in turn)",
               "  1 - 6\tsolver e, t, r, i, a, v from the current state on",
               "springs: white structural, green shear, blue flex (wide, beneath); orange: "
               "--show-springs"};
  const Size s = GetParam();
  const HudLayout l = layoutHud(text, s.w, s.h);
  EXPECT_TRUE(l.helpBox.inside(float(s.w / l.helpScale), float(s.h / l.helpScale)));
  EXPECT_LE(l.helpScale, l.scale);
  EXPECT_LE((l.helpBox.x1 - l.helpBox.x0) * l.helpScale, s.w);
}

INSTANTIATE_TEST_SUITE_P(Sizes, HudAtSize,
                         ::testing::Values(Size{320, 240}, Size{640, 480}, Size{800, 600},
                                           Size{1024, 768}, Size{1280, 720}, Size{1920, 1080},
                                           Size{2560, 1440}, Size{3840, 2160}),
                         [](const auto& info) {
                           return std::to_string(info.param.w) + "x" + std::to_string(info.param.h);
                         });

TEST(HudFont, GrowsWithThePicture) {
  EXPECT_EQ(hudFontScale(320, 240), 1.0);
  EXPECT_EQ(hudFontScale(800, 600), 1.5);
  EXPECT_LT(hudFontScale(1024, 768), hudFontScale(1920, 1080));
  EXPECT_LT(hudFontScale(1920, 1080), hudFontScale(3840, 2160));
}

}  // namespace
}  // namespace a3::render
