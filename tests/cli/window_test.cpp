// The window under Xvfb, driven by scripted keys: every system, wireframe, swing, screenshots.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "image.h"
#include "panel_pixels.h"
#include "run_command.h"
#include "scene/scene_registry.h"
#include "virtual_display.h"

namespace a3 {
namespace {

using test::runCommand;
using test::tmpPath;

// Every registered scene: `t` cycles through all of them.
const int kSystems = static_cast<int>(scenes().size());

/// a3 under a virtual X server; `timeout` makes sure a stuck window cannot hang the suite.
/// In a sanitizer build, leak checking is off for the window alone: the X server's GL driver
/// is unloaded before the leak check runs, so its never-freed allocations cannot be told from
/// ours (address and undefined-behaviour checks stay on).
std::string underXvfb(const std::string& args) {
  return test::VirtualDisplay::assignment() + " ASAN_OPTIONS=detect_leaks=0 timeout -k 5 90 " +
         std::string(A3_WINDOW) + " " + args;
}

std::size_t colourCount(const render::Image& img) {
  std::set<std::uint32_t> c;
  for (std::size_t p = 0; p + 3 < img.rgba.size(); p += 4)
    c.insert(img.rgba[p] << 16 | img.rgba[p + 1] << 8 | img.rgba[p + 2]);
  return c.size();
}

TEST(Window, CyclesEverySystemInWireframeAndSwingsThenSavesAScreenshot) {
  // Starting on the cloth: each `t` moves on; `w` and `s` are pressed on every system.
  std::string keys;
  for (int k = 0; k < kSystems; ++k) keys += "t w s w ";
  const std::string png = tmpPath("window-cycle.png");
  std::remove(png.c_str());
  const test::Result r = runCommand(underXvfb("r --size 640x480 --keys \"" + keys +
                                              "\" --quit-after 40 "
                                              "--screenshot " +
                                              png));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("saved screenshot"), std::string::npos) << r.out;
  const render::Image img = render::readPng(png);
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 480);
  EXPECT_GT(colourCount(img), 50u);
}

TEST(Window, EverySystemDrawsSomething) {
  // k presses of `t` from the cloth reach each system in turn; each picture has content.
  std::set<std::string> pictures;
  for (int k = 0; k < kSystems; ++k) {
    std::string keys = "w ";
    for (int i = 0; i < k; ++i) keys += "t ";
    const std::string png = tmpPath("window-system-" + std::to_string(k) + ".png");
    // One key a frame: the frames outlast the keys.
    const std::string frames = std::to_string(k + 12);
    const test::Result r =
        runCommand(underXvfb("r --size 320x240 --keys \"" + keys + "\" --quit-after " + frames +
                             " --screenshot " + png));
    ASSERT_EQ(r.status, 0) << r.out;
    const render::Image img = render::readPng(png);
    ASSERT_EQ(img.width, 320) << r.out;
    EXPECT_GT(colourCount(img), 20u) << "after " << k << " presses of t";
    pictures.insert(std::string(img.rgba.begin(), img.rgba.end()));
  }
  EXPECT_EQ(pictures.size(), std::size_t(kSystems));  // a different picture for each scene
}

TEST(Window, HelpPauseAndSingleStepRun) {
  const std::string png = tmpPath("window-help.png");
  const std::string saved = tmpPath("a3-screenshot-000.png");
  std::remove(saved.c_str());
  const test::Result r =
      runCommand("cd " + std::string(A3_TEST_TMP) + " && " +
                 underXvfb("e --keys \"h space dot dot r p\" --quit-after 10 --screenshot " + png));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_GT(colourCount(render::readPng(png)), 20u);
  // `p` saved a numbered screenshot in the current directory and said where.
  EXPECT_NE(r.out.find(saved), std::string::npos) << r.out;
  EXPECT_GT(colourCount(render::readPng(saved)), 20u);
}

// Every solver letter, cycling every scene with `t` and staying a few frames on each (so that
// each scene steps before the next `t`), with a screenshot (`p`) on each: no abort, exit 0, a
// picture of every scene. Where the solver cannot run a scene (i and v on the simple system)
// or is known to explode on it (the explicit ones on stiff-cloth), the window takes the
// scene's own solver and says so.
class WindowSolver : public ::testing::TestWithParam<char> {};

TEST_P(WindowSolver, CyclesEverySceneWithoutAbort) {
  const char letter = GetParam();
  const std::string dir = tmpPath(std::string("window-solver-") + letter);
  ASSERT_EQ(runCommand("rm -rf " + dir + " && mkdir -p " + dir).status, 0);
  std::string keys;
  for (int k = 0; k < kSystems; ++k) keys += "x x x p t ";
  const test::Result r =
      runCommand("cd " + dir + " && " +
                 underXvfb(std::string(1, letter) + " --size 320x240 --keys \"" + keys +
                           "\" --quit-after " + std::to_string(5 * kSystems + 2)));
  ASSERT_EQ(r.status, 0) << r.out;
  for (int k = 0; k < kSystems; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "/a3-screenshot-%03d.png", k);
    const render::Image img = render::readPng(dir + name);
    ASSERT_EQ(img.width, 320) << name << "\n" << r.out;
    EXPECT_GT(colourCount(img), 20u) << name;
  }
  if (letter == 'i' || letter == 'v') {
    EXPECT_NE(r.out.find("simple has none: switched to its own solver r"), std::string::npos)
        << r.out;
  }
  if (letter != 'i' && letter != 'a') {
    EXPECT_NE(r.out.find("explodes on stiff-cloth"), std::string::npos) << r.out;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryLetter, WindowSolver, ::testing::Values('e', 't', 'r', 'i', 'a', 'v'),
                         [](const auto& info) { return std::string(1, info.param); });

// Keys that cannot act on the scene say so, and a notice names what changed.
TEST(Window, KeysSayWhatTheyDidOrWhyNot) {
  const test::Result simple =
      runCommand(underXvfb("r --system simple --keys \"d s c\" --quit-after 5"));
  ASSERT_EQ(simple.status, 0) << simple.out;
  for (const char* said :
       {"a3: the simple system has no wind", "a3: the simple system has no pinned particles",
        "a3: the simple system has no cloth surface to texture"})
    EXPECT_NE(simple.out.find(said), std::string::npos) << said << "\n" << simple.out;
  const test::Result swing = runCommand(underXvfb("r --keys \"s s\" --quit-after 5"));
  EXPECT_NE(swing.out.find("a3: swing on\n"), std::string::npos) << swing.out;
  EXPECT_NE(swing.out.find("a3: swing stops at the end of its period"), std::string::npos)
      << swing.out;
  // `t` from the cloth to the rope: RK4 at 0.01 is beyond the rope's 0.0095, and only the step
  // changes (the rope's own solver is RK4).
  const int rope = static_cast<int>(findScene("rope") - &scenes()[0]);
  const int cloth = static_cast<int>(findScene("cloth") - &scenes()[0]);
  std::string keys;
  for (int k = 0; k < (rope - cloth + kSystems) % kSystems; ++k) keys += "t ";
  const test::Result toRope = runCommand(
      underXvfb("r 0.01 --keys \"" + keys + "\" --quit-after " + std::to_string(kSystems + 2)));
  EXPECT_NE(toRope.out.find("explodes on rope (stable up to h = 0.0095): its own step instead, "
                            "r (RK4) at h = 0.005"),
            std::string::npos)
      << toRope.out;
}

/// The cloth's upper outline against the dark background, column by column: in how many
/// columns the step down from background (luma < 40) to cloth (luma > 150) passes through
/// intermediate pixels, as a share of the columns that have such a step within 6 pixels.
double smoothOutlineShare(const render::Image& img) {
  auto luma = [&](int x, int y) {
    const std::uint8_t* p = img.pixel(x, y);
    return (299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000;
  };
  long steps = 0, smooth = 0;
  for (int x = 0; x < img.width; ++x)
    for (int y = img.height / 6; y + 8 < img.height; ++y) {
      if (luma(x, y) >= 40) continue;
      int z = y + 1;
      while (z < y + 7 && luma(x, z) >= 40 && luma(x, z) <= 150) ++z;
      if (z < y + 7 && luma(x, z) > 150) {
        ++steps;
        smooth += z > y + 1;
        break;
      }
    }
  EXPECT_GT(steps, 200) << "the cloth's outline should cross most columns";
  return steps ? double(smooth) / double(steps) : 0.0;
}

// The window's anti-aliasing (smoothed outlines, docs/picture.md): paused at t = 0, the
// cloth's outline passes through intermediate colours in most columns; with --no-aa in few.
TEST(Window, TheClothsOutlineIsAntiAliasedUnlessNoAa) {
  const std::string aa = tmpPath("window-aa.png"), plain = tmpPath("window-no-aa.png");
  ASSERT_EQ(runCommand(underXvfb("r --keys \"space e\" --quit-after 3 --screenshot " + aa)).status,
            0);
  ASSERT_EQ(
      runCommand(underXvfb("r --no-aa --keys \"space e\" --quit-after 3 --screenshot " + plain))
          .status,
      0);
  const double smooth = smoothOutlineShare(render::readPng(aa));
  const double jagged = smoothOutlineShare(render::readPng(plain));
  EXPECT_GT(smooth, 0.4);
  EXPECT_LT(jagged, 0.15);
}

// Each overlay's key toggles it and says so; the strain overlay colours the cloth.
TEST(Window, OverlayKeysToggleEachOverlay) {
  const std::string png = tmpPath("window-overlays.png");
  const test::Result r =
      runCommand(underXvfb("i --keys \"x n f v n f v\" --quit-after 30 --screenshot " + png));
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* said : {"a3: overlay strain on\n", "a3: overlay contacts on\n",
                           "a3: overlay forces on\n", "a3: overlay velocities on\n",
                           "a3: overlay contacts off\n", "a3: overlay velocities off\n"})
    EXPECT_NE(r.out.find(said), std::string::npos) << said << "\n" << r.out;
  // The white cloth turned to the strain's colours: many strongly coloured pixels.
  const render::Image img = render::readPng(png);
  long coloured = 0;
  for (std::size_t p = 0; p + 3 < img.rgba.size(); p += 4) {
    const int hi = std::max({img.rgba[p], img.rgba[p + 1], img.rgba[p + 2]});
    const int lo = std::min({img.rgba[p], img.rgba[p + 1], img.rgba[p + 2]});
    coloured += hi - lo > 100;
  }
  EXPECT_GT(coloured, 5000) << "the strain overlay should colour the cloth";
}

// The guard against a solver known to explode holds however a scene is reached: named on the
// command line, it runs its own solver with a notice (as `t` gives it); the handout's own
// command, a solver and a step without a scene, runs as asked after a warning.
TEST(Window, ASolverKnownToExplodeIsGuardedOnTheCommandLineToo) {
  const test::Result named = runCommand(underXvfb("t 0.01 --system stiff-cloth --quit-after 40"));
  EXPECT_EQ(named.status, 0) << named.out;
  EXPECT_NE(named.out.find("explodes on stiff-cloth (stable up to h = 0.00017): switched to its "
                           "own solver i (ImplicitEuler) at h = 0.0333333"),
            std::string::npos)
      << named.out;
  EXPECT_EQ(named.out.find("diverged"), std::string::npos) << named.out;
  // The window runs in real time and the energy check stops Euler at t = 0.8 s: 1000 frames
  // last longer than that at any frame rate this window reaches (about 230 fps at 800 x 600).
  const test::Result handout = runCommand(underXvfb("e 0.05 --quit-after 1000"));
  EXPECT_NE(handout.out.find("a3: solver e (Euler) at h = 0.05 explodes on cloth (stable up to "
                             "h = 0.018), expect a blow-up; its own solver r at h = 0.01 holds it"),
            std::string::npos)
      << handout.out;
  EXPECT_NE(handout.out.find("diverged at step"), std::string::npos) << handout.out;
  EXPECT_EQ(handout.status, 3) << handout.out;
}

/// The line of `out` that starts with `prefix`, or "" when none does.
std::string lineStarting(const std::string& out, const std::string& prefix) {
  const std::size_t at = out.find(prefix);
  if (at == std::string::npos) return "";
  return out.substr(at, out.find('\n', at) - at);
}

// The panel is a column at the left in its opaque background, the scene beside it; Tab (or
// --no-panel) hides it and gives the whole window back to the scene.
TEST(Window, ThePanelIsDrawnBesideTheSceneAndTabHidesIt) {
  for (const char* size : {"800x600", "1000x700"}) {
    SCOPED_TRACE(size);
    const std::string shown = tmpPath("window-panel.png"), hidden = tmpPath("window-no-panel.png");
    const std::string off = tmpPath("window-panel-off.png");
    const std::string run = std::string("r --size ") + size + " --quit-after 12 --screenshot ";
    ASSERT_EQ(runCommand(underXvfb(run + shown)).status, 0);
    ASSERT_EQ(runCommand(underXvfb("--keys tab " + run + hidden)).status, 0);
    ASSERT_EQ(runCommand(underXvfb("--no-panel " + run + off)).status, 0);
    const render::Image a = render::readPng(shown), b = render::readPng(hidden);
    const render::Image c = render::readPng(off);
    const int w = a.width, left = app::panelWidth(w, a.height);
    EXPECT_GT(test::panelShare(a, 0, left), 0.4) << "no panel at the left";
    EXPECT_LT(test::panelShare(a, left, w), 0.01) << "the panel reaches into the scene";
    for (const render::Image* none : {&b, &c}) {
      EXPECT_LT(test::panelShare(*none, 0, w), 0.01) << "a hidden panel is drawn";
      // The scene fills the window: the floor's and the cloth's shades in the left column too.
      std::set<std::uint32_t> shades;
      for (int y = none->height / 2; y < none->height; ++y)
        for (int x = 0; x < left; ++x) {
          const std::uint8_t* p = &none->rgba[(std::size_t(y) * w + x) * 4];
          shades.insert(p[0] << 16 | p[1] << 8 | p[2]);
        }
      EXPECT_GT(shades.size(), 10u) << "the scene does not take the panel's place";
    }
  }
}

// The panel's actions go through what the keys do: choosing a solver says what key 4 says;
// choosing a scene from the list guards it as `t` does (the explicit solver leaves stiff-cloth
// for its own); the grid restarts the scene; an unknown scene is refused before the window.
TEST(Window, ThePanelsActionsDoWhatTheKeysDo) {
  const test::Result key = runCommand(underXvfb("r --keys 4 --quit-after 4"));
  const test::Result panel = runCommand(underXvfb("r --keys solver=i --quit-after 4"));
  ASSERT_EQ(key.status, 0) << key.out;
  ASSERT_EQ(panel.status, 0) << panel.out;
  const std::string said = lineStarting(key.out, "a3: solver i");
  EXPECT_FALSE(said.empty()) << key.out;
  EXPECT_EQ(lineStarting(panel.out, "a3: solver i"), said) << panel.out;

  const auto& all = scenes();
  std::size_t stiff = 0;
  while (stiff < all.size() && all[stiff].name != "stiff-cloth") ++stiff;
  ASSERT_TRUE(stiff > 0 && stiff < all.size());
  const std::string before(all[stiff - 1].name);
  const test::Result t = runCommand(underXvfb("e --system " + before + " --keys t --quit-after 4"));
  const test::Result chosen = runCommand(underXvfb("e --keys scene=stiff-cloth --quit-after 4"));
  const std::string guard = lineStarting(t.out, "a3: solver e");
  EXPECT_NE(guard.find("explodes on stiff-cloth"), std::string::npos) << t.out;
  EXPECT_EQ(lineStarting(chosen.out, "a3: solver e"), guard) << chosen.out;

  const test::Result grid = runCommand(underXvfb("r --keys grid=8 --quit-after 4"));
  EXPECT_EQ(grid.status, 0) << grid.out;
  EXPECT_NE(grid.out.find("a3: scene restarted with the panel's parameters"), std::string::npos)
      << grid.out;
  const test::Result bad =
      runCommand("env -u DISPLAY " + std::string(A3_WINDOW) + " r --keys scene=nowhere");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("scene=nowhere: expected one of"), std::string::npos) << bad.out;
}

TEST(Window, WithoutADisplayItSaysWhatToDo) {
  const test::Result r = runCommand("env -u DISPLAY " + std::string(A3_WINDOW) + " r");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("no display; run under xvfb-run, or use a3-headless --png"),
            std::string::npos)
      << r.out;
}

TEST(Window, BadScriptedKeysExitTwo) {
  const test::Result r =
      runCommand("env -u DISPLAY " + std::string(A3_WINDOW) + " r --keys \"t bogus\"");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("bogus"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace a3
