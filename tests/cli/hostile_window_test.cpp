// Hostile use of the window under Xvfb: tiny sizes, solvers that cannot step a scene, options
// it does not honour, full disks, and scripted runs that diverge. `timeout` bounds each run, so
// a hang shows as status 124.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "a3/stepper_registry.h"
#include "image.h"
#include "run_command.h"
#include "scene/scene_registry.h"
#include "virtual_display.h"

namespace a3 {
namespace {

using test::Result;

/// As in window_test.cpp: a virtual X server, leak checking off for the GL driver's sake.
Result window(const std::string& args) {
  return test::runCommand(test::VirtualDisplay::assignment() +
                          " ASAN_OPTIONS=detect_leaks=0 timeout -k 5 60 " + std::string(A3_WINDOW) +
                          " " + args);
}

bool contains(const std::string& out, const std::string& what) {
  return out.find(what) != std::string::npos;
}

TEST(HostileWindow, EverySizeDownToOneByOneDrawsAndQuits) {
  for (const char* size : {"1x1", "1x200", "200x1", "2x2"}) {
    const std::string png = test::tmpPath(std::string("hostile-window-") + size + ".png");
    std::filesystem::remove(png);
    const Result r =
        window(std::string("r --size ") + size + " --quit-after 10 --screenshot " + png);
    ASSERT_EQ(r.status, 0) << size << ": " << r.out;
    const render::Image img = render::readPng(png);
    EXPECT_EQ(std::to_string(img.width) + "x" + std::to_string(img.height), size);
  }
}

TEST(HostileWindow, EverySolverOnASceneItCannotStepIsRefusedNotAborted) {
  for (const StepperInfo& s : steppers()) {
    const Result r = window(std::string(1, s.letter) + " --system simple --quit-after 3");
    if (s.mechanicalOnly) {
      EXPECT_EQ(r.status, 2) << s.letter << ": " << r.out;
      EXPECT_TRUE(contains(r.out, "needs a mechanical system")) << r.out;
    } else {
      EXPECT_EQ(r.status, 0) << s.letter << ": " << r.out;
    }
    // A scene of rigid constraints: a solver that cannot step them says so before the window.
    const Result bead = window(std::string(1, s.letter) + " --system bead --quit-after 3");
    if (s.rigidConstraints) {
      EXPECT_EQ(bead.status, 0) << s.letter << ": " << bead.out;
    } else {
      EXPECT_EQ(bead.status, 2) << s.letter << ": " << bead.out;
      EXPECT_TRUE(contains(bead.out, "cannot step rigid constraints")) << bead.out;
    }
  }
}

TEST(HostileWindow, CyclingIntoASceneTheSolverCannotStepPassesOverIt) {
  // From the cloth, `t` reaches every scene, the simple one included.
  std::string keys;
  const int presses = static_cast<int>(scenes().size());
  for (int k = 0; k < presses; ++k) keys += "t ";
  for (const char* solver : {"i", "v"}) {
    const Result r = window(std::string(solver) + " --keys \"" + keys + "\" --quit-after " +
                            std::to_string(presses + 2));
    EXPECT_EQ(r.status, 0) << solver << ": " << r.out;
  }
}

TEST(HostileWindow, RunOptionsItDoesNotHonourAreRefused) {
  for (const char* option : {"--until 3", "--steps 10", "--csv x.csv", "--every 2"}) {
    const Result r = window(std::string("r ") + option + " --quit-after 3");
    EXPECT_EQ(r.status, 2) << option << ": " << r.out;
    EXPECT_TRUE(contains(r.out, "does not take it")) << r.out;
  }
  const Result help = window("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_FALSE(contains(help.out, "--until")) << help.out;
  EXPECT_FALSE(contains(help.out, "--csv")) << help.out;
}

TEST(HostileWindow, AScreenshotThatCannotBeWrittenIsAnError) {
  Result r = window("r --quit-after 3 --screenshot /dev/full");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "cannot write screenshot '/dev/full': No space left on device"))
      << r.out;
  EXPECT_FALSE(contains(r.out, "saved")) << r.out;
  // A missing folder is found before the window opens.
  r = window("r --quit-after 3 --screenshot /nonexistent-dir/s.png");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "No such file or directory")) << r.out;
  // A name that says another format, before the window opens.
  r = window("r --quit-after 3 --screenshot shot.jpg");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "--screenshot 'shot.jpg': the picture is a PNG")) << r.out;
}

TEST(HostileWindow, AScriptedRunWhoseScreenshotKeyFailedExitsTwo) {
  // `p` writes into the current folder; one removed after the run entered it refuses every new
  // file (also to root). The run goes on to its end, and exits 2.
  const std::string dir = test::tmpPath("hostile-window-gone");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Result r = test::runCommand("cd " + dir + " && rmdir " + dir + " && " +
                                    test::VirtualDisplay::assignment() +
                                    " ASAN_OPTIONS=detect_leaks=0 timeout -k 5 60 " +
                                    std::string(A3_WINDOW) + " r --keys p --quit-after 4");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "a3: error: cannot write screenshot 'a3-screenshot-000.png'"))
      << r.out;
  EXPECT_FALSE(contains(r.out, "saved")) << r.out;
}

TEST(HostileWindow, AScreenshotNeverOverwritesTheScene) {
  const std::string scene = test::tmpPath("hostile-window-scene.json");
  std::ofstream(scene) << R"({"system": {"type": "cloth"}})";
  const Result r = window("r --scene " + scene + " --quit-after 3 --screenshot " + scene);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "is the scene file")) << r.out;
}

TEST(HostileWindow, BadScenesAndValuesExitTwo) {
  const std::string deep = test::tmpPath("hostile-window-deep.json");
  std::ofstream(deep) << std::string(80000, '[');
  for (const std::string& args :
       {"r --scene " + deep, std::string("r --scene /dev/zero"), std::string("r --quit-after ''"),
        std::string("r --quit-after 1e3"), std::string("r --scene ''"),
        std::string("r --screenshot ''"), std::string("r --keys ''"),
        std::string("r --screenshot --keys s"), std::string("r --keys --screenshot x.png")}) {
    const Result r = window(args + " --quit-after 3");
    EXPECT_EQ(r.status, 2) << args << ": " << r.out;
  }
}

TEST(HostileWindow, AScriptedRunThatDivergedExitsThreeWithTheMessage) {
  // Paused at once, then single steps of forward Euler at h = 0.5: the cloth blows up.
  const std::string steps = "space dot dot dot dot dot dot dot dot dot dot";
  for (const std::string& keys : {steps, steps + " r"}) {  // also after a reset
    const Result r = window("e 0.5 --keys \"" + keys + "\" --quit-after 14");
    EXPECT_EQ(r.status, 3) << keys << ": " << r.out;
    EXPECT_TRUE(contains(r.out, "a3: diverged at step")) << r.out;
  }
  // A run that did not diverge still exits 0.
  EXPECT_EQ(window("r --keys \"space dot dot\" --quit-after 5").status, 0);
}

}  // namespace
}  // namespace a3
