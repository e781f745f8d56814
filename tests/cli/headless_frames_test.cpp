// a3-headless's pictures as a user asks for them: --png, --size, --frames/--fps, bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "image.h"
#include "panel_pixels.h"
#include "run_command.h"

namespace a3 {
namespace {

using test::runCommand;
using test::tmpPath;

std::string headless(const std::string& args) { return std::string(A3_HEADLESS) + " " + args; }

/// Distinct colours of an image: a blank picture has one.
std::size_t colourCount(const render::Image& img) {
  std::set<std::uint32_t> c;
  for (std::size_t p = 0; p + 3 < img.rgba.size(); p += 4)
    c.insert(img.rgba[p] << 16 | img.rgba[p + 1] << 8 | img.rgba[p + 2]);
  return c.size();
}

TEST(HeadlessPng, WritesTheRequestedSize) {
  const std::string png = tmpPath("headless-size.png");
  std::remove(png.c_str());
  const test::Result r = runCommand(headless("r --steps 200 --size 320x200 --png " + png));
  ASSERT_EQ(r.status, 0) << r.out;
  const render::Image img = render::readPng(png);
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 200);
  EXPECT_GT(colourCount(img), 50u);
}

TEST(HeadlessPng, DefaultSizeIs800x600) {
  const std::string png = tmpPath("headless-default.png");
  const test::Result r = runCommand(headless("r --steps 10 --png " + png));
  ASSERT_EQ(r.status, 0) << r.out;
  const render::Image img = render::readPng(png);
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, 600);
}

TEST(HeadlessPng, TwoRunsGiveIdenticalBytes) {
  for (const char* mode : {"--smooth", "--wireframe"}) {
    const std::string a = tmpPath("headless-a.png"), b = tmpPath("headless-b.png");
    const std::string args = std::string("r --steps 200 --size 200x150 ") + mode + " --png ";
    ASSERT_EQ(runCommand(headless(args + a)).status, 0);
    ASSERT_EQ(runCommand(headless(args + b)).status, 0);
    const std::string bytesA = test::slurp(a), bytesB = test::slurp(b);
    EXPECT_FALSE(bytesA.empty());
    EXPECT_EQ(bytesA, bytesB) << mode;
  }
}

TEST(HeadlessPng, SmoothAndWireframeDiffer) {
  const std::string a = tmpPath("headless-smooth.png"), b = tmpPath("headless-wire.png");
  ASSERT_EQ(runCommand(headless("r --steps 200 --size 200x150 --smooth --png " + a)).status, 0);
  ASSERT_EQ(runCommand(headless("r --steps 200 --size 200x150 --wireframe --png " + b)).status, 0);
  EXPECT_NE(render::readPng(a).rgba, render::readPng(b).rgba);
}

// The HUD's text (--hud --no-panel) is drawn over the anti-aliased picture, not over one pass of
// it: below the HUD's boxes (the status and the plot, in the top 100 rows at 800 x 600) the
// picture with --hud is the one without, pixel for pixel, in a single PNG and in every frame of a
// series.
TEST(HeadlessPng, TheHudKeepsTheAntiAliasing) {
  const std::string plain = tmpPath("hud-off.png"), hud = tmpPath("hud-on.png");
  const std::string noAa = tmpPath("hud-no-aa.png"), frames = tmpPath("hud-frames");
  std::filesystem::remove_all(frames);
  ASSERT_EQ(runCommand(headless("r --steps 100 --png " + plain)).status, 0);
  ASSERT_EQ(runCommand(headless("r --steps 100 --hud --no-panel --png " + hud)).status, 0);
  ASSERT_EQ(runCommand(headless("r --steps 100 --hud --no-panel --no-aa --png " + noAa)).status, 0);
  ASSERT_EQ(runCommand(headless("r --until 1 --fps 1 --hud --no-panel --frames " + frames)).status,
            0);
  const render::Image a = render::readPng(plain), b = render::readPng(hud);
  const render::Image c = render::readPng(noAa), f = render::readPng(frames + "/frame_00001.png");
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  const std::size_t below = std::size_t(100) * a.width * 4;
  auto same = [&](const render::Image& x) {
    return std::equal(a.rgba.begin() + std::ptrdiff_t(below), a.rgba.end(),
                      x.rgba.begin() + std::ptrdiff_t(below));
  };
  EXPECT_TRUE(same(b)) << "--hud changed the scene's pixels";
  EXPECT_TRUE(same(f)) << "the series' frame at 1 s differs from the final picture at 1 s";
  EXPECT_FALSE(same(c)) << "--no-aa with --hud should not be anti-aliased";
  EXPECT_GT(colourCount(b), colourCount(c) * 3 / 2);
}

/// Distinct colours of the columns [x0, x1) of an image.
std::size_t colourCount(const render::Image& img, int x0, int x1) {
  std::set<std::uint32_t> c;
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = &img.rgba[(std::size_t(y) * img.width + x) * 4];
      c.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
  return c.size();
}

// --hud draws the window's panel: a column at the left in the panel's opaque background (its
// widgets and text over it), and the scene beside it, never under it; without --hud, or with
// --no-panel, no column of that colour.
TEST(HeadlessPng, TheHudDrawsThePanelBesideTheScene) {
  for (const char* size : {"800x600", "1920x1080"}) {
    SCOPED_TRACE(size);
    const std::string plain = tmpPath("panel-off.png"), panel = tmpPath("panel-on.png");
    const std::string text = tmpPath("panel-text.png");
    const std::string run = std::string("r --steps 100 --size ") + size;
    ASSERT_EQ(runCommand(headless(run + " --png " + plain)).status, 0);
    ASSERT_EQ(runCommand(headless(run + " --hud --png " + panel)).status, 0);
    ASSERT_EQ(runCommand(headless(run + " --hud --no-panel --png " + text)).status, 0);
    const render::Image a = render::readPng(plain), b = render::readPng(panel);
    const render::Image c = render::readPng(text);
    const int w = b.width, left = app::panelWidth(w, b.height);
    ASSERT_GT(left, w / 4);
    EXPECT_GT(test::panelShare(b, 0, left), 0.4) << "no panel at the left";
    EXPECT_GT(colourCount(b, 0, left), 20u) << "the panel has no text or widgets";
    EXPECT_LT(test::panelShare(b, left, w), 0.01) << "the panel reaches into the scene";
    EXPECT_GT(colourCount(b, left, w), 50u) << "no scene beside the panel";
    for (const render::Image* none : {&a, &c})
      EXPECT_LT(test::panelShare(*none, 0, w), 0.01) << "a panel without --hud or with --no-panel";
  }
}

// The scene beside the panel is anti-aliased as a whole picture is: --no-aa gives it far fewer
// colours.
TEST(HeadlessPng, TheSceneBesideThePanelKeepsTheAntiAliasing) {
  const std::string aa = tmpPath("panel-aa.png"), noAa = tmpPath("panel-no-aa.png");
  ASSERT_EQ(runCommand(headless("r --steps 100 --hud --png " + aa)).status, 0);
  ASSERT_EQ(runCommand(headless("r --steps 100 --hud --no-aa --png " + noAa)).status, 0);
  const render::Image a = render::readPng(aa), b = render::readPng(noAa);
  const int left = app::panelWidth(a.width, a.height);
  EXPECT_GT(colourCount(a, left, a.width), colourCount(b, left, b.width) * 3 / 2);
}

TEST(HeadlessFrames, RateIsIndependentOfTheStepSize) {
  // One simulated second at 10 frames per second: frames at t = 0, 0.1, …, 1.0, whatever h is.
  // (RK4 is stable on the default cloth up to h ≈ 2.8 / ω_max ≈ 0.0146 s.)
  for (const char* h : {"0.01", "0.0125", "0.007"}) {
    const std::string dir = tmpPath(std::string("frames-") + h);
    std::filesystem::remove_all(dir);
    const test::Result r = runCommand(
        headless(std::string("r ") + h + " --until 1 --fps 10 --size 64x48 --frames " + dir));
    ASSERT_EQ(r.status, 0) << r.out;
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      (void)entry;
      ++count;
    }
    EXPECT_EQ(count, 11) << "h = " << h;
    EXPECT_TRUE(std::filesystem::exists(dir + "/frame_00000.png"));
    EXPECT_TRUE(std::filesystem::exists(dir + "/frame_00010.png"));
    EXPECT_EQ(render::readPng(dir + "/frame_00010.png").width, 64);
  }
}

struct BadPicture {
  const char* args;
  const char* mustSay;
  friend void PrintTo(const BadPicture& c, std::ostream* os) { *os << "a3-headless " << c.args; }
};

class HeadlessBadPicture : public ::testing::TestWithParam<BadPicture> {};

TEST_P(HeadlessBadPicture, ExitsTwoWithAClearMessage) {
  const test::Result r = runCommand(headless(GetParam().args));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(GetParam().mustSay), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HeadlessBadPicture,
    ::testing::Values(BadPicture{"r --steps 1 --fps 0 --frames /tmp", "--fps"},
                      BadPicture{"r --steps 1 --fps -3 --frames /tmp", "--fps"},
                      BadPicture{"r --steps 1 --fps 30", "--fps"},
                      BadPicture{"r --steps 1 --wireframe --smooth --png x.png", "--smooth"},
                      BadPicture{"r --steps 1 --show-springs 225 --png x.png", "--show-springs"},
                      BadPicture{"r --steps 1 --png /nonexistent-dir/x.png", "cannot write"},
                      BadPicture{"r --steps 1 --overlay strain,stress --png x.png",
                                 "--overlay: 'stress' is not an overlay; expected strain"}),
    [](const auto& info) { return "case" + std::to_string(info.index); });

}  // namespace
}  // namespace a3
