// Hostile but realistic use of a3-headless (and of the parser underneath), one group per class
// of issue: crashes, wrong exit 0, lost output, unbounded input, torn or stale output,
// ignored values, scenes that cannot be read back, late failures and unclear messages. Every
// command is bounded by `timeout`, so a regression shows as a failure, never as a hung suite.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "image.h"
#include "run_command.h"
#include "scene/scene_builder.h"
#include "scene/scene_json.h"

namespace a3 {
namespace {

namespace fs = std::filesystem;
using test::Result;
using test::slurp;

const std::string kHeadless = A3_HEADLESS;

/// a3-headless with args, at most 60 s (a hang fails with status 124).
Result run(const std::string& args) {
  return test::runCommand("timeout -k 5 60 " + kHeadless + " " + args);
}

/// A fresh folder for one test's files.
std::string folder(const std::string& name) {
  const std::string dir = test::tmpPath("hostile/" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::size_t lines(const std::string& out) {
  std::size_t n = 0;
  for (char c : out) n += c == '\n';
  return n;
}

bool contains(const std::string& out, const std::string& what) {
  return out.find(what) != std::string::npos;
}

/// Files in dir whose names start with "." (the temporaries of unfinished outputs).
std::vector<std::string> hiddenFiles(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string()[0] == '.') out.push_back(e.path().string());
  return out;
}

const char* const kCloth = R"({"system": {"type": "cloth"}})";

// --- 1. Crashes: deep nesting, long bracketed strings in the printer ---

TEST(HostileCrash, EightyThousandLevelsOfArraysAreRefusedNamingTheLimit) {
  const std::string dir = folder("deep");
  writeFile(dir + "/deep.json", std::string(80000, '['));
  const Result r = run("r --scene " + dir + "/deep.json --steps 1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "nesting deeper than 64 levels")) << r.out;
  EXPECT_EQ(lines(r.out), 1u) << r.out;
}

TEST(HostileCrash, DeepObjectsAndDeepValuesInsideAValidSceneAreRefused) {
  const std::string dir = folder("deep-objects");
  std::string objects;
  for (int k = 0; k < 80000; ++k) objects += "{\"a\":";
  writeFile(dir + "/objects.json", objects);
  // A valid scene whose "name" is a deep array: the value would be quoted in the message.
  writeFile(dir + "/name.json", "{\"system\": {\"type\": \"cloth\"}, \"name\": " +
                                    std::string(100, '[') + std::string(100, ']') + "}");
  for (const char* f : {"objects.json", "name.json"}) {
    const Result r = run("r --scene " + dir + "/" + f + " --steps 1");
    EXPECT_EQ(r.status, 2) << f << ": " << r.out;
    EXPECT_TRUE(contains(r.out, "nesting deeper than 64")) << r.out;
  }
}

TEST(HostileCrash, SixtyFourLevelsAreAllowedAndQuotedShortly) {
  // 1 (the scene) + 63 levels: within the limit, a wrong type, and a short quote.
  const std::string text = "{\"system\": {\"type\": \"cloth\"}, \"name\": " + std::string(63, '[') +
                           std::string(63, ']') + "}";
  try {
    parseScene(text, "deep.json");
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, "name: found [[[[")) << what;
    EXPECT_LT(what.size(), 200u) << what;
  }
}

TEST(HostileCrash, BracketsInsideStringsDoNotCountAsNesting) {
  const std::string dir = folder("string-brackets");
  writeFile(dir + "/s.json",
            "{\"name\": \"" + std::string(80000, '[') + "\", \"system\": {\"type\": \"cloth\"}}");
  const Result r = run("r --scene " + dir + "/s.json --steps 1");
  EXPECT_EQ(r.status, 0) << r.out.substr(0, 300);
}

TEST(HostileCrash, PrintSceneWithALongBracketedListInAStringRoundTrips) {
  const std::string dir = folder("long-list");
  std::string list = "[";
  for (int k = 0; k < 20000; ++k) list += (k ? "," : "") + std::to_string(k);
  list += "]";
  writeFile(dir + "/s.json", "{\"name\": \"" + list + "\", \"description\": \"" + list +
                                 "\", \"system\": {\"type\": \"cloth\"}}");
  const Result r = test::runCommand(kHeadless + " r --scene " + dir + "/s.json --print-scene > " +
                                    dir + "/printed.json");
  ASSERT_EQ(r.status, 0) << r.out;
  const SceneSpec back = loadSceneFile(dir + "/printed.json");
  EXPECT_EQ(back.name, list);
  EXPECT_EQ(back.description, list);
}

TEST(HostileCrash, ThePrinterKeepsEveryStringExactly) {
  const std::vector<std::string> names = {"[4,5]",
                                          "[4, 5]",
                                          "[ 1 ,2 ]",
                                          "\"[1,2]\"",
                                          "[1,\n2]",
                                          "back\\slash [3,4]",
                                          "[]",
                                          "[-1e5]",
                                          std::string("nul \0 inside", 12),
                                          "tab\tand\nnewline \x01\x1f",
                                          "\xc3\xa9t\xc3\xa9 [1,2]",
                                          std::string(5000, ']'),
                                          "{\"a\": [1, 2]}"};
  for (const std::string& name : names) {
    SceneSpec spec = parseScene(kCloth, "s.json");
    spec.name = name;
    spec.description = name + name;
    const std::string printed = sceneToJson(spec);
    const SceneSpec back = parseScene(printed, "printed.json");
    EXPECT_EQ(back.name, name);
    EXPECT_EQ(back.description, name + name);
    EXPECT_EQ(sceneToJson(back), printed);
  }
  // The numbers of the scene itself are still one array per line.
  EXPECT_TRUE(contains(sceneToJson(parseScene(kCloth, "s.json")), "\"origin\": [-1.0, 1.0,"));
}

// --- 2. Wrong exit 0: counts that overflow, implicit Euler under a huge force ---

struct Case {
  const char* label;
  const char* args;
  const char* mustSay;
  friend void PrintTo(const Case& c, std::ostream* os) { *os << "a3-headless " << c.args; }
};
std::string caseName(const ::testing::TestParamInfo<Case>& info) { return info.param.label; }

class RefusedWithOneLine : public ::testing::TestWithParam<Case> {};

TEST_P(RefusedWithOneLine, ExitsTwo) {
  const Result r = run(GetParam().args);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, GetParam().mustSay)) << r.out;
  EXPECT_EQ(lines(r.out), 1u) << "one line: " << r.out;
  EXPECT_FALSE(contains(r.out, "steps=")) << "the run went on: " << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    HostileCounts, RefusedWithOneLine,
    ::testing::Values(
        Case{"TinyStepOneSecond", "r 1e-300 --until 1", "needs 1e+300 steps"},
        Case{"HugeUntil", "r --until 1e17", "needs 1e+19 steps"},
        Case{"HugeUntilImplicit", "i --until 1e300", "expected at most 1000000000000000 steps"},
        Case{"TinyStepDefaultDuration", "r 1e-300", "the default duration 5 s"},
        Case{"JustOverTheLimit", "r 0.01 --until 10000000000001", "expected at most"},
        Case{"UntilShorterThanAStep", "r --until 1e-12", "shorter than one step"},
        Case{"UntilSubnormal", "r 0.5 --until 4.9e-324", "shorter than one step"},
        Case{"StepsOverflow", "r --steps 99999999999999999999",
             "--steps '99999999999999999999' is too large"},
        Case{"StepsExponent", "r --steps 1e18", "--steps '1e18' is not a whole number"},
        Case{"StepsOverTheLimit", "r --steps 1000000000000001", "from 0 to 1000000000000000"},
        Case{"StepsFraction", "r --steps 2.5", "is not a whole number"},
        Case{"StepsHex", "r --steps 0x10", "is not a whole number"},
        Case{"EveryOverflow", "r --steps 3 --every 99999999999999999999", "--every"},
        Case{"EveryExponent", "r --steps 3 --every 1e3", "is not a whole number"},
        Case{"UntilInfinite", "r --until inf", "--until 'inf' is not finite"},
        Case{"UntilNaN", "r --until nan", "is not finite"},
        Case{"UntilOverflow", "r --until 1e400", "is not finite"},
        Case{"TolGarbage", "a --steps 1 --tol 1e-6x", "--tol '1e-6x' is not a number"},
        Case{"FpsGarbage", "r --steps 1 --frames /nonexistent-dir --fps 30fps", "--fps"},
        Case{"QuitAfterIsAWindowOption", "r --quit-after 3", "--quit-after"},
        Case{"ShowSpringsFraction", "r --steps 1 --show-springs 1.5", "--show-springs '1.5'"},
        Case{"ShowSpringsHuge", "r --steps 1 --show-springs 99999999999",
             "--show-springs '99999999999' is too large"},
        Case{"SizeHuge", "r --size 99999999999999 --steps 1", "cloth grid must be an integer"},
        Case{"ImageSideHuge", "r --size 10x99999999999 --steps 1", "image sides must be"},
        Case{"SizeSigned", "r --size +15 --steps 1", "neither a cloth grid size"},
        Case{"SizeSpaces", "r --size ' 15' --steps 1", "neither a cloth grid size"}),
    caseName);

TEST(HostileCounts, ZeroTimeAndZeroStepsAreStillAllowed) {
  for (const char* args : {"r --until 0", "r --steps 0", "i 1e-300 --steps 2"}) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 0) << args << ": " << r.out;
  }
}

TEST(HostileImplicit, HugeGravityDivergesUnderEverySolverImplicitEulerIncluded) {
  const std::string dir = folder("huge-force");
  // 1e200: the forces overflow |b|; 1e160: the forces are finite but |b|² overflows.
  for (const char* g : {"1e200", "1e160"}) {
    const std::string scene = dir + "/g" + g + ".json";
    writeFile(scene, std::string(
                         R"({"system": {"type": "cloth"}, "effects": [{"type": "gravity", "g": )") +
                         g + "}]}");
    for (const StepperInfo& s : steppers()) {
      const Result r = run(std::string(1, s.letter) + " --scene " + scene + " --steps 5 --csv " +
                           dir + "/out.csv");
      EXPECT_EQ(r.status, 3) << s.letter << " g = " << g << ": " << r.out;
      EXPECT_TRUE(contains(r.out, "diverged at step 1")) << r.out;
      EXPECT_FALSE(contains(slurp(dir + "/out.csv"), "nan")) << s.letter;
    }
  }
}

TEST(HostileImplicit, OverflowingStiffnessIsADivergenceWithItsCause) {
  const std::string dir = folder("huge-stiffness");
  writeFile(dir + "/k.json", R"({"system": {"type": "cloth"}, "effects": [{"type": "gravity"},
      {"type": "springs", "structural": 1e300, "shear": 1e300, "flex": 1e300}]})");
  const Result r = run("i --scene " + dir + "/k.json --steps 3");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(contains(r.out, "implicit Euler")) << r.out;
}

TEST(HostileImplicit, TheStepReportsTheDivergenceAndLeavesNoFrozenState) {
  Scene scene = buildScene(parseScene(R"({"system": {"type": "cloth", "n": 4},
      "effects": [{"type": "gravity", "g": 1e200}]})",
                                      "g.json"));
  const State start = scene.system->state();
  Simulation sim(std::move(scene.system), findStepper('i')->make(), 1.0 / 30);
  EXPECT_FALSE(sim.step());
  ASSERT_TRUE(sim.divergence().has_value());
  EXPECT_TRUE(contains(*sim.divergence(), "implicit Euler")) << *sim.divergence();
  EXPECT_TRUE(sim.stepper().lastStep().diverged);
  EXPECT_EQ(sim.system().state(), start);  // the last sane state is kept
}

// --- 3. Output lost: full disks and devices ---

/// a3-headless under a file-size limit of kb KiB, as a full disk would stop it (SIGXFSZ
/// ignored, so writes past the limit fail with EFBIG).
Result runLimited(int kb, const std::string& args) {
  return test::runCommand("timeout -k 5 60 sh -c \"ulimit -f " + std::to_string(kb) +
                          "; trap '' XFSZ; exec " + kHeadless + " " + args + "\"");
}

TEST(HostileOutput, DevFullIsAnErrorForEveryOutput) {
  for (const char* args : {"r --steps 2 --png /dev/full", "r --steps 2 --csv /dev/full",
                           "r --steps 2 --csv /dev/full --every 2"}) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.out;
    EXPECT_TRUE(contains(r.out, "'/dev/full': No space left on device")) << r.out;
    EXPECT_FALSE(contains(r.out, "wrote")) << r.out;
  }
}

TEST(HostileOutput, StdoutOnAFullDiskIsAnError) {
  for (const char* args :
       // --help is longer than stdout's buffer: its write fails before the final flush.
       {"r --print-scene", "r --steps 1", "--help", "r --steps 1 --system simple"}) {
    // In braces: only stdout goes to the full device, the message comes back.
    const Result r = test::runCommand("{ " + kHeadless + " " + args + " > /dev/full; }");
    EXPECT_EQ(r.status, 2) << args << ": " << r.out;
    EXPECT_TRUE(contains(r.out, "cannot write to standard output: No space left on device"))
        << r.out;
  }
}

TEST(HostileOutput, FramesOnAFullDiskStopWithAnErrorAndLeaveOnlyWholeFrames) {
  const std::string dir = folder("frames-full");
  const Result r = runLimited(4, "r --until 3 --size 200x150 --frames " + dir + "/f");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "File too large")) << r.out;
  EXPECT_FALSE(contains(r.out, "frames to")) << r.out;
  for (const auto& e : fs::directory_iterator(dir + "/f"))
    EXPECT_GT(render::readPng(e.path().string()).width, 0) << e.path() << " is not whole";
  EXPECT_TRUE(hiddenFiles(dir + "/f").empty());
}

TEST(HostileOutput, ALargePngOrCsvCutByAFullDiskLeavesNothingThatLooksWhole) {
  const std::string dir = folder("large-output");
  writeFile(dir + "/old.png", "the previous picture");
  Result r = runLimited(20, "r --steps 3 --size 1000x1000 --png " + dir + "/old.png");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "cannot write PNG file")) << r.out;
  EXPECT_EQ(slurp(dir + "/old.png"), "the previous picture");  // untouched
  r = runLimited(100, "r --until 3 --csv " + dir + "/t.csv");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "cannot write CSV file")) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/t.csv"));
  EXPECT_TRUE(hiddenFiles(dir).empty());
}

// --- 4. Unbounded input: devices, pipes, directories, size, NUL bytes ---

INSTANTIATE_TEST_SUITE_P(
    HostileInput, RefusedWithOneLine,
    ::testing::Values(
        Case{"DevZero", "r --scene /dev/zero --steps 1", "'/dev/zero' is not a regular file"},
        Case{"DevStdin", "r --scene /dev/stdin --steps 1 < /dev/zero", "is not a regular file"},
        Case{"Directory", "r --scene / --steps 1", "scene file '/' is a directory"},
        Case{"WindowOnlyOptionOnHeadless", "r --keys t", "--keys"},
        Case{"MisspeltSystem", "r --steps 1 --system clth",
             "unknown system 'clth' (did you mean 'cloth'?); expected one of"},
        Case{"MisspeltSystemTwoLetters", "r --steps 1 --system drpae-bw",
             "(did you mean 'drape-bw'?)"},
        Case{"FarFromEverySystem", "r --steps 1 --system zzzzzz",
             "unknown system 'zzzzzz'; expected one of"}),
    caseName);

TEST(HostileInput, AFifoIsRefusedWithoutWaitingForAWriter) {
  const std::string dir = folder("fifo");
  ASSERT_EQ(::mkfifo((dir + "/pipe.json").c_str(), 0600), 0);
  const Result r = run("r --scene " + dir + "/pipe.json --steps 1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "is not a regular file")) << r.out;
}

TEST(HostileInput, TheSizeLimitIsOneMiBInclusive) {
  const std::string dir = folder("size");
  std::string text = kCloth;
  writeFile(dir + "/at.json", text + std::string(kMaxSceneBytes - text.size(), ' '));
  writeFile(dir + "/over.json", text + std::string(kMaxSceneBytes - text.size() + 1, ' '));
  EXPECT_EQ(run("r --scene " + dir + "/at.json --steps 1").status, 0);
  const Result r = run("r --scene " + dir + "/over.json --steps 1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "larger than 1048576 bytes (1 MiB)")) << r.out;
  EXPECT_THROW(parseScene(text + std::string(kMaxSceneBytes, ' '), "text"), SceneError);
}

TEST(HostileInput, ANulByteOrTrailingGarbageIsAnError) {
  const std::string dir = folder("nul");
  const std::string good = kCloth;
  const std::vector<std::string> bad = {
      good + std::string(1, '\0') + "garbage", good + std::string(1, '\0'),
      std::string("{\"name\": \"a\0b\", ", 15) + "\"system\": {\"type\": \"cloth\"}}",
      good + " garbage", good + good};
  for (std::size_t k = 0; k < bad.size(); ++k) {
    const std::string path = dir + "/bad" + std::to_string(k) + ".json";
    writeFile(path, bad[k]);
    const Result r = run("r --scene " + path + " --steps 1");
    EXPECT_EQ(r.status, 2) << k << ": " << r.out;
    EXPECT_EQ(lines(r.out), 1u) << r.out;
    if (bad[k].find('\0') != std::string::npos) {
      EXPECT_TRUE(contains(r.out, "a NUL byte")) << r.out;
    }
  }
}

// --- 6. Torn or stale output: signals, old frames, outputs over inputs ---

TEST(HostileTorn, AnInterruptedRunLeavesThePreviousFileAndNoTemporary) {
  const std::string dir = folder("signals");
  for (const char* sig : {"INT", "TERM", "HUP", "QUIT", "USR1", "USR2", "ALRM", "XCPU"}) {
    const std::string csv = dir + "/t.csv";
    writeFile(csv, "the previous trajectory");
    // A run far longer than the second it gets.
    const Result r = test::runCommand("timeout --preserve-status -s " + std::string(sig) + " 1 " +
                                      kHeadless + " r 0.0001 --until 100000 --csv " + csv +
                                      " --size 8x8 --png " + dir + "/p.png");
    EXPECT_GE(r.status, 128) << sig << ": " << r.out;  // ended by the signal
    EXPECT_TRUE(contains(r.out, "stopped by SIG" + std::string(sig))) << sig << ": " << r.out;
    EXPECT_EQ(slurp(csv), "the previous trajectory") << sig;
    EXPECT_FALSE(fs::exists(dir + "/p.png")) << sig;
    EXPECT_TRUE(hiddenFiles(dir).empty()) << sig;
  }
}

TEST(HostileTorn, FramesRefuseAFolderWithOldFramesUnlessOverwrite) {
  const std::string dir = folder("stale") + "/f";
  ASSERT_EQ(run("r --until 0.5 --size 16x12 --frames " + dir).status, 0);
  const std::size_t before = std::distance(fs::directory_iterator(dir), fs::directory_iterator());
  Result r = run("r --until 0.1 --size 16x12 --frames " + dir);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "already holds " + std::to_string(before) + " frames")) << r.out;
  EXPECT_TRUE(contains(r.out, "--overwrite")) << r.out;
  r = run("r --until 0.1 --size 16x12 --frames " + dir + " --overwrite");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "removed " + std::to_string(before) + " older frames")) << r.out;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 4);
  EXPECT_FALSE(fs::exists(dir + "/frame_00010.png"));
  // Other files in the folder are not frames: they stay.
  writeFile(dir + "/notes.txt", "keep");
  EXPECT_EQ(run("r --until 0.1 --size 16x12 --frames " + dir + " --overwrite").status, 0);
  EXPECT_EQ(slurp(dir + "/notes.txt"), "keep");
}

TEST(HostileTorn, AnOutputNeverOverwritesTheScene) {
  const std::string dir = folder("over-input");
  const std::string scene = dir + "/scene.json";
  writeFile(scene, kCloth);
  fs::create_symlink(scene, dir + "/link.json");
  fs::create_hard_link(scene, dir + "/hard.json");
  for (const std::string& out :
       {scene, dir + "/../over-input/scene.json", dir + "/link.json", dir + "/hard.json"}) {
    for (const char* option : {"--csv", "--png"}) {
      const Result r = run("r --steps 2 --scene " + scene + " " + option + " " + out);
      EXPECT_EQ(r.status, 2) << option << " " << out << ": " << r.out;
      EXPECT_TRUE(contains(r.out, "is the scene file")) << r.out;
    }
  }
  EXPECT_EQ(slurp(scene), kCloth);
  const Result r = run("r --steps 2 --csv " + dir + "/a.out --png " + dir + "/./a.out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "name the same file")) << r.out;
}

// --- 7. Silently ignored values: empty strings ---

INSTANTIATE_TEST_SUITE_P(
    HostileEmpty, RefusedWithOneLine,
    ::testing::Values(Case{"Scene", "r --scene '' --steps 1", "--scene: found an empty value"},
                      Case{"Csv", "r --csv '' --steps 1", "--csv: found an empty value"},
                      Case{"Png", "r --png '' --steps 1", "--png: found an empty value"},
                      Case{"Frames", "r --frames '' --steps 1", "--frames: found an empty value"},
                      Case{"Step", "r '' --steps 1", "stepsize: found an empty value"},
                      Case{"Solver", "'' --steps 1", "solver: found an empty value"},
                      Case{"Steps", "r --steps ''", "--steps: found an empty value"},
                      Case{"Until", "r --until ''", "--until: found an empty value"},
                      Case{"Every", "r --steps 1 --every ''", "--every: found an empty value"},
                      Case{"Tol", "a --steps 1 --tol ''", "--tol: found an empty value"},
                      Case{"Size", "r --steps 1 --size ''", "--size: found an empty value"},
                      Case{"System", "r --steps 1 --system ''", "--system: found an empty value"},
                      Case{"ShowSprings", "r --steps 1 --show-springs ''",
                           "--show-springs: found an empty value"},
                      Case{"Fps", "r --steps 1 --frames x --fps ''",
                           "--fps: found an empty value"}),
    caseName);

// --- 8. A scene printed that cannot be read back ---

TEST(HostileReadBack, SizeThatLeavesAPinOutsideTheGridIsRefusedNamingPinFileAndRange) {
  const std::string dir = folder("pins");
  const std::string scene = dir + "/big.json";
  writeFile(scene, R"({"system": {"type": "cloth", "n": 30, "pins": [[0, 0], [0, 20]]}})");
  for (const char* what : {" --print-scene", " --steps 1"}) {
    const Result r = run("r --scene " + scene + " --size 10" + what);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "--size 10 does not fit the scene: " + scene +
                                    ": system.pins[1]: found [0,20], expected a grid position "
                                    "inside the 10 x 10 cloth (0..9)"))
        << r.out;
  }
  // A size that holds the pins prints a scene that reads back and runs.
  const Result r = test::runCommand(kHeadless + " r --scene " + scene +
                                    " --size 21 --print-scene > " + dir + "/printed.json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(run("r --scene " + dir + "/printed.json --steps 1").status, 0);
}

TEST(HostileReadBack, SizeKeepsAConstraintsParticleAtItsRowAndColumnOrRefuses) {
  // Before, --size 7 moved the rod on particle 14 (row 0, column 14 of the 15 x 15 cloth) onto
  // particle 14 of the 7 x 7 one: row 2.
  const std::string dir = folder("rods");
  const std::string scene = dir + "/rods.json";
  writeFile(scene, R"({"system": {"type": "cloth", "n": 15, "pins": []}, "constraints": [
      {"type": "rod", "particle": 0, "point": [-1, 1.6, 0]},
      {"type": "rod", "particle": 224, "other": 14}]})");
  for (const char* what : {" --print-scene", " --steps 1"}) {
    const Result r = run("r --scene " + scene + " --size 7" + what);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "--size 7 does not fit the scene: " + scene +
                                    ": constraints[1].particle: found 224, row 14, column 14 "
                                    "of the 15 x 15 cloth, expected a particle inside the 7 x 7"))
        << r.out;
    EXPECT_EQ(lines(r.out), 1u) << r.out;
  }
  // At 20 x 20, particle 224 (row 14, column 14) is 14 * 20 + 14 and particle 14 stays 14.
  const std::string printed = dir + "/printed.json";
  const Result r =
      test::runCommand(kHeadless + " r --scene " + scene + " --size 20 --print-scene > " + printed);
  ASSERT_EQ(r.status, 0) << r.out;
  const SceneSpec spec = loadSceneFile(printed);
  ASSERT_EQ(spec.constraints.size(), 2u);
  const std::string json = sceneToJson(spec);
  EXPECT_TRUE(contains(json, "\"particle\": 294")) << json;
  EXPECT_TRUE(contains(json, "\"other\": 14")) << json;
  EXPECT_TRUE(contains(json, "\"particle\": 0")) << json;
  EXPECT_EQ(run("r --scene " + printed + " --steps 1").status, 0);
}

TEST(HostileReadBack, EveryBuiltInSceneAtAnySizePrintsWhatReadsBack) {
  const std::string dir = folder("sizes");
  for (const char* system : {"cloth", "flag", "drape", "stiff-cloth"})
    for (const char* size : {"2", "3", "40"}) {
      const std::string printed = dir + "/" + system + size + ".json";
      ASSERT_EQ(test::runCommand(kHeadless + " r --system " + system + " --size " + size +
                                 " --print-scene > " + printed)
                    .status,
                0);
      const Result r = run("r --scene " + printed + " --steps 1");
      EXPECT_EQ(r.status, 0) << system << " " << size << ": " << r.out;
    }
}

// --- 9. Failures found late: outputs are checked before the run ---

TEST(HostileLate, BadOutputsAreFoundBeforeAnEndlessRun) {
  // 10^12 steps would take days: only a check before the run can answer within the timeout.
  const std::string dir = folder("late");
  writeFile(dir + "/file", "x");
  for (const std::string& out : std::vector<std::string>{
           "--png /nonexistent-dir/x.png", "--csv /nonexistent-dir/x.csv", "--png " + dir,
           "--csv " + dir,
           // A frame every 10^6 s: within the series' bound, so the folder is what is refused.
           "--frames " + dir + "/file --fps 0.000001", "--frames /proc/a3-frames --fps 0.000001"}) {
    const Result r = run("r --steps 1000000000000 " + out);
    EXPECT_EQ(r.status, 2) << out << ": " << r.out;
    EXPECT_TRUE(contains(r.out, "cannot ")) << r.out;
    EXPECT_EQ(lines(r.out), 1u) << r.out;
  }
}

TEST(HostileLate, AnOutputErrorAfterADivergenceKeepsTheDivergenceMessage) {
  const Result r = run("e 0.5 --steps 20 --png /dev/full");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(contains(r.out, "cannot write PNG file '/dev/full': No space left")) << r.out;
  EXPECT_TRUE(contains(r.out, "diverged at step")) << r.out;
}

// --- 10. Messages: one line, what is accepted, escaped names ---

INSTANTIATE_TEST_SUITE_P(
    HostileMessages, RefusedWithOneLine,
    ::testing::Values(
        Case{"ExtraPositionals", "r 0.01 2 --", "unexpected argument '2'"},
        Case{"ExtraPositionalSaysWhatIsAccepted", "r 0.01 2",
             "expected a solver letter, an optional step size and options"},
        Case{"UnknownOptionListsTheOptions", "r --frobnicate", "expected one of --help, --system"},
        Case{"MissingValue", "r --csv", "--csv: a value is missing"},
        // An option where a value belongs: the value is missing, never the next option.
        Case{"OptionAsFileName", "r --csv --steps 5",
             "--csv: found the option '--steps' where its value belongs"},
        Case{"OptionAsNumber", "r --steps --until 1",
             "--steps: found the option '--until' where its value belongs"},
        Case{"OptionAfterEquals", "r --steps=--until", "--steps: found the option '--until'"},
        Case{"ShortOptionAsValue", "r --steps 1 --size -h", "--size: found the option '-h'"},
        Case{"OptionAsScene", "r --system --csv x.csv",
             "--system: found the option '--csv' where its value belongs"},
        Case{"OptionAsFolder", "r --steps 1 --frames --png x.png",
             "a path that starts with '-' is given as ./NAME"},
        Case{"NegativeNumberIsStillAValue", "r --steps -1", "--steps -1 is negative"},
        Case{"MissingSolver", "--steps 1", "solver is required; expected a solver letter: e"},
        Case{"Excludes", "r --steps 1 --until 1", "--steps excludes --until"},
        Case{"PngReason", "r --steps 1 --png /nonexistent-dir/x.png",
             "'/nonexistent-dir/x.png': No such file or directory"},
        Case{"SolverNeedsMechanical", "i --system simple --steps 1", "needs a mechanical system"},
        Case{"SolverCannotStepRigidConstraints", "i --system rope --steps 1",
             "solver i (ImplicitEuler) cannot step rigid constraints"},
        Case{"ControlCharactersInTheSolver", "\"$(printf 'r\\001')\" --steps 1",
             "unknown solver 'r\\x01'"},
        Case{"SwingNotATime", "r --steps 1 --swing soon", "--swing 'soon' is not a number"},
        Case{"SwingStopBeforeStart", "r --steps 1 --swing 3:1",
             "--swing '3:1': expected START[:STOP]"},
        Case{"SwingNegative", "r --steps 1 --swing -1", "--swing '-1': expected START[:STOP]"},
        Case{"SwingOnTheSimpleSystem", "r --steps 1 --system simple --swing 1",
             "--swing: the simple system has no pins to swing"},
        // Outputs that would do other than asked, found before the run.
        Case{"HudWithoutAPicture", "r --steps 1 --hud",
             "--hud draws the status and the energy plot into pictures; expected --png FILE"},
        Case{"PngNamedAsAnotherFormat", "r --steps 1 --png out.jpg",
             "--png 'out.jpg': the picture is a PNG; expected a file name ending in .png"},
        Case{"PngIsTheFramesFolder", "r --steps 1 --png same.png --frames same.png",
             "--png 'same.png' is the --frames folder; expected a file outside it"}),
    caseName);

TEST(HostileMessages, ControlCharactersInANameStayInsideTheOneLineSummary) {
  const std::string dir = folder("names");
  writeFile(dir + "/n.json",
            "{\"name\": \"two\\nlines\\u001b[31m\\ttab\", "
            "\"system\": {\"type\": \"cloth\"}}");
  Result r = run("r --scene " + dir + "/n.json --steps 1");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(lines(r.out), 1u) << r.out;
  EXPECT_TRUE(contains(r.out, "system=two\\nlines\\x1b[31m\\ttab solver=r")) << r.out;
  // The divergence message names the scene in one line too.
  r = run("e 0.5 --scene " + dir + "/n.json --steps 20");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_EQ(lines(r.out), 1u) << r.out;
}

TEST(HostileMessages, ControlCharactersInScenesAreEscapedInParseErrors) {
  for (const char* text : {"{\"system\": {\"type\": \"cloth\"}, \"a\\nb\": 1}",
                           "{\"system\": {\"type\": \"cloth\", \"n\": \"x\\ny\"}}",
                           "{\"system\": {\"type\": \"cl\\noth\"}}"}) {
    try {
      parseScene(text, "bad\nfile.json");
      FAIL() << "accepted " << text;
    } catch (const SceneError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_TRUE(contains(what, "\\n")) << what;
    }
  }
}

TEST(HostileMessages, AnUnnamedSceneIsCalledByItsSystem) {
  const std::string dir = folder("unnamed");
  writeFile(dir + "/u.json", R"({"system": {"type": "chain"}})");
  const Result r = run("r --scene " + dir + "/u.json --steps 1");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "system=chain solver=r")) << r.out;
}

TEST(HostileMessages, ASceneFileNameWithANewlineIsEscaped) {
  const std::string dir = folder("file-names");
  const std::string path = dir + "/bad\nname.json";
  writeFile(path, "{");
  const Result r = run("r --steps 1 --scene '" + path + "'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(lines(r.out), 1u) << r.out;
  EXPECT_TRUE(contains(r.out, "bad\\nname.json")) << r.out;
}

// --- 11. Outputs that never destroy data: links, devices, modes, locks, series ---

TEST(HostileTarget, AnOutputThroughALinkWritesTheLinksTargetAndKeepsTheLink) {
  const std::string dir = folder("link-target");
  fs::create_directories(dir + "/data");
  writeFile(dir + "/data/run.csv", "stale");
  fs::create_symlink("data/run.csv", dir + "/link.csv");      // relative, to a file
  fs::create_symlink("data/new.png", dir + "/dangling.png");  // to a file not yet there
  const Result r =
      run("r --steps 2 --csv " + dir + "/link.csv --size 16x12 --png " + dir + "/dangling.png");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::is_symlink(dir + "/link.csv"));
  EXPECT_TRUE(fs::is_symlink(dir + "/dangling.png"));
  EXPECT_EQ(slurp(dir + "/data/run.csv").rfind("step,t,particle", 0), 0u);
  EXPECT_EQ(render::readPng(dir + "/data/new.png").width, 16);
  EXPECT_TRUE(hiddenFiles(dir).empty());
  EXPECT_TRUE(hiddenFiles(dir + "/data").empty());
}

TEST(HostileTarget, AnOutputWhoseLinkLeadsToAnInputOrAnotherOutputIsRefused) {
  const std::string dir = folder("link-clash");
  writeFile(dir + "/scene.json", kCloth);
  fs::create_symlink("scene.json", dir + "/to-scene.csv");
  fs::create_symlink("out.csv", dir + "/to-out.png");  // dangling: out.csv is not written yet
  fs::create_directories(dir + "/frames");
  fs::create_symlink("frames/frame_00000.png", dir + "/to-frame.csv");
  const std::pair<std::string, const char*> cases[] = {
      {"--scene " + dir + "/scene.json --csv " + dir + "/to-scene.csv", "is the scene file"},
      {"--csv " + dir + "/out.csv --png " + dir + "/to-out.png", "name the same file"},
      {"--frames " + dir + "/frames --csv " + dir + "/to-frame.csv", "--frames"}};
  for (const auto& [args, says] : cases) {
    const Result r = run("r --steps 2 " + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.out;
    EXPECT_TRUE(contains(r.out, says)) << r.out;
    EXPECT_EQ(lines(r.out), 1u) << r.out;
  }
  EXPECT_EQ(slurp(dir + "/scene.json"), kCloth);
  EXPECT_FALSE(fs::exists(dir + "/out.csv"));
  EXPECT_FALSE(fs::exists(dir + "/frames/frame_00000.png"));
}

TEST(HostileTarget, DevStdoutRedirectedToAFileIsWrittenThroughNeverReplaced) {
  const std::string dir = folder("dev-stdout");
  const Result r = test::runCommand("{ " + kHeadless + " r --steps 2 --csv /dev/stdout > " + dir +
                                    "/out.txt; }");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
  EXPECT_TRUE(contains(slurp(dir + "/out.txt"), "step,t,particle")) << slurp(dir + "/out.txt");
}

TEST(HostileTarget, AReplacedFileKeepsItsMode) {
  const std::string dir = folder("mode");
  for (const fs::perms mode : {fs::perms(0640), fs::perms(0600), fs::perms(0664)}) {
    writeFile(dir + "/t.csv", "old");
    fs::permissions(dir + "/t.csv", mode);
    const Result r = run("r --steps 1 --csv " + dir + "/t.csv");
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(fs::status(dir + "/t.csv").permissions() & fs::perms::all, mode);
  }
}

TEST(HostileTarget, AFileTheUserMayNotWriteIsNotReplacedThroughItsFolder) {
  // A write-protected file in a folder anyone may write: open would refuse it, so the output
  // does too, though a rename would succeed. Root may write it: then run as nobody.
  const std::string dir = folder("protected");
  fs::permissions(dir, fs::perms::all);
  writeFile(dir + "/t.csv", "keep");
  fs::permissions(dir + "/t.csv", fs::perms(0444));
  std::string as;
  if (::geteuid() == 0) {
    if (test::runCommand("command -v setpriv").status != 0) GTEST_SKIP() << "no setpriv";
    as = "setpriv --reuid=nobody --regid=nogroup --clear-groups ";
    // nobody must reach the folder and run the program for the case to mean anything.
    if (test::runCommand(as + "sh -c 'echo > " + dir + "/probe && " + kHeadless + " --help'")
            .status != 0)
      GTEST_SKIP() << "nobody cannot reach " << dir;
    fs::remove(dir + "/probe");
  }
  const Result r = test::runCommand("timeout -k 5 60 " + as + kHeadless + " r --steps 1 --csv " +
                                    dir + "/t.csv");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "Permission denied")) << r.out;
  EXPECT_EQ(slurp(dir + "/t.csv"), "keep");
  EXPECT_TRUE(hiddenFiles(dir).empty());
}

TEST(HostileTarget, OutputNamesUpToTheFileSystemsLimitWork) {
  const std::string dir = folder("long-names");
  for (const std::size_t length : {240u, 244u, 250u, 255u}) {
    const std::string name = std::string(length - 4, 'a') + ".csv";
    const Result r = run("r --steps 1 --csv " + dir + "/" + name);
    EXPECT_EQ(r.status, 0) << length << ": " << r.out;
    EXPECT_TRUE(fs::exists(dir + "/" + name)) << length;
  }
  EXPECT_TRUE(hiddenFiles(dir).empty());
}

TEST(HostileTarget, AFileSizeLimitEndsWithAMessageAndNoTemporary) {
  const std::string dir = folder("xfsz");
  // SIGXFSZ as the shell leaves it (default: it would kill the process without a word).
  const Result r = test::runCommand("timeout -k 5 60 sh -c \"ulimit -f 64; exec " + kHeadless +
                                    " r --until 3 --csv " + dir + "/t.csv\"");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "cannot write CSV file")) << r.out;
  EXPECT_TRUE(contains(r.out, "File too large")) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/t.csv"));
  EXPECT_TRUE(hiddenFiles(dir).empty());
}

TEST(HostileSeries, ASecondWriterOfASeriesFolderIsRefused) {
  const std::string dir = folder("series-lock") + "/f";
  fs::create_directories(dir);
  // Another run holds the folder (the lock a run takes, taken here by the test).
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  for (const char* option : {"--frames", "--obj"}) {
    const Result r = run("r --until 0.1 --size 16x12 " + std::string(option) + " " + dir);
    EXPECT_EQ(r.status, 2) << option << ": " << r.out;
    EXPECT_TRUE(contains(r.out, "is being written by another run")) << r.out;
    EXPECT_EQ(lines(r.out), 1u) << r.out;
  }
  EXPECT_TRUE(fs::is_empty(dir));
  ::close(fd);
  // Released, and both series may share one folder.
  const Result r = run("r --until 0.1 --size 16x12 --frames " + dir + " --obj " + dir);
  EXPECT_EQ(r.status, 0) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    HostileSeries, RefusedWithOneLine,
    ::testing::Values(Case{"CsvInsideTheFrames",
                           "r --steps 1 --frames hostile-f --csv hostile-f/frame_00000.png",
                           "is a file the --frames series in 'hostile-f' writes"},
                      Case{"PngInsideTheMeshes",
                           "r --steps 1 --obj hostile-o --png ./hostile-o/mesh_00002.obj",
                           "is a file the --obj series"},
                      Case{"EndlessSeries", "r --until 1e9 --fps 1000 --obj hostile-never",
                           "expected at most 100000"},
                      Case{"EndlessFrames", "r --steps 1000000000 --frames hostile-never",
                           "expected at most 100000"}),
    caseName);

TEST(HostileSeries, RefusedSeriesCreateNothing) {
  for (const char* name : {"hostile-f", "hostile-o", "hostile-never"})
    EXPECT_FALSE(fs::exists(name)) << name;
}

// --- 12. Resources: memory ---

TEST(HostileResources, OutOfMemoryOnEveryThreadSaysWhatRanOutAndWhatToTry) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "a limit on the address space leaves AddressSanitizer no room";
#endif
  // A grid of a million particles in 600 MB of address space, on one thread and on two (where
  // the springs' blocks allocate on the helper thread too).
  for (const char* threads : {"1", "2"}) {
    const Result r = test::runCommand("timeout -k 5 120 sh -c \"ulimit -v 600000; exec " +
                                      kHeadless + " r --system cloth --size 1024 --steps 1 " +
                                      "--threads " + threads + "\"");
    EXPECT_EQ(r.status, 2) << threads << ": " << r.out;
    EXPECT_TRUE(contains(r.out, "out of memory")) << r.out;
    EXPECT_TRUE(contains(r.out, "--size N")) << r.out;
    EXPECT_EQ(lines(r.out), 1u) << r.out;
  }
}

TEST(HostileResources, APictureShortOfAddressSpaceStopsWithTheMessageNeverACrash) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "a limit on the address space leaves AddressSanitizer no room";
#endif
  // Mesa crashed (SIGSEGV in a draw, SIGABRT from its shader compiler's bad_alloc) anywhere in
  // a band of limits below what a picture needs; now the address space is checked first.
  for (const char* outputs : {"--png p.png --hud", "--frames f"})
    for (const char* size : {"64x64", "1000x1000"})
      for (int mb = 350; mb <= 850; mb += 50) {
        const std::string dir = folder("address-space");
        const Result r = test::runCommand("cd " + dir + " && timeout -k 5 120 sh -c \"ulimit -v " +
                                          std::to_string(mb * 1024) + "; exec " + kHeadless +
                                          " r --steps 1 --size " + size + " " + outputs + "\"");
        EXPECT_TRUE(r.status == 0 || r.status == 2) << mb << " MB, " << size << ": " << r.out;
        if (r.status == 2) {
          EXPECT_TRUE(contains(r.out, "out of memory") && contains(r.out, "a smaller picture"))
              << r.out;
        }
      }
  // With room, it draws.
  const Result r = test::runCommand("cd " + folder("address-space") +
                                    " && timeout -k 5 120 sh -c \"ulimit -v 2000000; exec " +
                                    kHeadless + " r --steps 1 --size 64x64 --png p.png\"");
  EXPECT_EQ(r.status, 0) << r.out;
}

// --- 13. Values the parser took silently, and errors without their field ---

std::string parseError(const std::string& text) {
  try {
    parseScene(text, "t.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(HostileValues, ADuplicateKeyIsRefusedNamingTheKeyAndTheFile) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"system": {"type": "cloth", "n": 4, "n": 5}})",
       "t.json: system.n: the key appears twice"},
      {R"({"system": {"type": "cloth"}, "system": {"type": "chain"}})", "t.json: system: the key"},
      {R"({"system": {"type": "cloth"}, "effects": [{"type": "wind"}, {"type": "wind",
          "speed": 1, "speed": 2}]})",
       "t.json: effects[1].speed: the key appears twice"}};
  for (const auto& [text, says] : cases) {
    const std::string what = parseError(text);
    EXPECT_TRUE(contains(what, says)) << what;
    EXPECT_EQ(lines(what), 0u) << what;
  }
  // Among many keys, the last repeating the first (the keys are looked up in a set).
  std::string wide = R"({"system": {"type": "cloth"}, "x": {)";
  for (int k = 0; k < 5000; ++k) wide += "\"k" + std::to_string(k) + "\": 0, ";
  wide += R"("k0": 1}})";
  EXPECT_TRUE(contains(parseError(wide), "t.json: x.k0: the key appears twice"))
      << parseError(wide);
  // The same key in two objects is no duplicate.
  EXPECT_EQ(parseError(R"({"system": {"type": "cloth"}, "effects": [{"type": "wind"},
                          {"type": "sphere"}]})"),
            "accepted");
}

TEST(HostileValues, AChebyshevRhoBeyondWhereTheSweepsHoldIsRefused) {
  // 0.999 was accepted and gave the hanging 1 kg cloth thousands of joules under RK4.
  const std::string what = parseError(R"({"system": {"type": "cloth"}, "effects": [
      {"type": "strainLimit", "chebyshev": 0.999}]})");
  EXPECT_TRUE(contains(what,
                       "t.json: effects[0].chebyshev: found 0.999, expected a finite number "
                       "from 0 to 0.95"))
      << what;
  EXPECT_EQ(parseError(R"({"system": {"type": "cloth"}, "effects": [
      {"type": "strainLimit", "chebyshev": 0.95}]})"),
            "accepted");
}

TEST(HostileValues, NumbersAreQuotedAsTheyWereWritten) {
  // nlohmann prints 2e6 as 2000000.0 and 1E-3 as 0.001: a message quotes the file's own text.
  const std::pair<const char*, const char*> cases[] = {
      {R"({"system": {"type": "cloth", "origin": [1.50, 2E7, -0.0]}})",
       "system.origin: found [1.50,2E7,-0.0], expected a point within 1e6"},
      {R"({"system": {"type": "cloth", "width": 1.0e-0, "mass": 2.50e200}})",
       "system.mass: found 2.50e200, expected"},
      {R"({"system": {"type": "cloth"}, "effects": [{"type": "wind", "speed": 1e-3},
          {"type": "sphere", "radius": -25e-1}]})",
       "effects[1].radius: found -25e-1, expected"},
      {R"({"system": {"type": "cloth"}, "solver": "i", "step": 0.0e5})", "step: found 0.0e5"}};
  for (const auto& [text, says] : cases) {
    const std::string what = parseError(text);
    EXPECT_TRUE(contains(what, says)) << what;
  }
}

TEST(HostileValues, ANumberBeyondADoubleNamesItsField) {
  const std::string what = parseError(R"({"system": {"type": "cloth", "n": 1e999}})");
  EXPECT_TRUE(contains(what, "t.json: system.n: number overflow parsing '1e999'")) << what;
  EXPECT_TRUE(contains(what, "expected a number of at most 1.8e308")) << what;
}

TEST(HostileValues, ADirectionIsNormalisedAtAnyScale) {
  // |v|² underflows below 1e-154 and overflows above 1e154: the wind at [1e200, 0, 0] vanished,
  // a normal [0, 1e-200, 0] was refused as zero. Scaled first, each is the unit vector.
  const std::string dir = folder("directions");
  std::string reference;
  for (const char* x : {"1", "1e200", "1e-200", "4.9e-324", "1.7e308"}) {
    const std::string scene = dir + "/wind-" + x + ".json";
    writeFile(scene, std::string(R"({"system": {"type": "cloth", "n": 5}, "effects": [)") +
                         R"({"type": "wind", "direction": [)" + x + R"(, 0, 0], "speed": 3}]})");
    const std::string csv = dir + "/wind-" + x + ".csv";
    const Result r = run("r 0.01 --steps 20 --every 20 --scene " + scene + " --csv " + csv);
    ASSERT_EQ(r.status, 0) << x << ": " << r.out;
    if (reference.empty()) reference = slurp(csv);
    EXPECT_EQ(slurp(csv), reference) << "the wind along [" << x << ", 0, 0]";
  }
  for (const char* normal : {"[0, 0, 1e-200]", "[0, 0, -1e300]", "[1e-310, 0, 1e-310]"})
    EXPECT_EQ(parseError(std::string(R"({"system": {"type": "bead", "normal": )") + normal + "}}"),
              "accepted")
        << normal;
  EXPECT_TRUE(contains(parseError(R"({"system": {"type": "bead", "normal": [0, 0, 0]}})"),
                       "t.json: system.normal: found [0,0,0], expected a non-zero normal"))
      << parseError(R"({"system": {"type": "bead", "normal": [0, 0, 0]}})");
}

// --- 14. Scenes that start where no step can help: exit 2, naming the field ---

struct SceneCase {
  const char* label;
  const char* json;
  const char* mustSay;
  friend void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.json; }
};

class BadSceneExitsTwo : public ::testing::TestWithParam<SceneCase> {};

TEST_P(BadSceneExitsTwo, NamingTheFileAndWhatIsAccepted) {
  const std::string dir = folder(std::string("bad-scene-") + GetParam().label);
  const std::string scene = dir + "/s.json";
  writeFile(scene, GetParam().json);
  for (const char* solver : {"r", "e"}) {
    const Result r = run(std::string(solver) + " --steps 3 --scene " + scene);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(contains(r.out, scene + ": " + GetParam().mustSay)) << r.out;
    EXPECT_EQ(lines(r.out), 1u) << "one line: " << r.out;
    EXPECT_FALSE(contains(r.out, "diverged at step")) << r.out;
  }
}

INSTANTIATE_TEST_SUITE_P(
    HostileStart, BadSceneExitsTwo,
    ::testing::Values(
        // Before: exit 3, "diverged at step 1 ... try a smaller step".
        SceneCase{"FarOrigin", R"({"system": {"type": "cloth", "origin": [2e6, 0, 0]}})",
                  "system.origin: found [2e6,0,0], expected a point within 1e6"},
        SceneCase{"HugeSphere",
                  R"({"system": {"type": "cloth"}, "effects": [{"type": "sphere",
                      "radius": 1e300}]})",
                  "effects[0].radius: found 1e300, expected a finite number from 0 (exclusive) "
                  "to 1e+06"},
        SceneCase{"FarSphere",
                  R"({"system": {"type": "cloth"}, "effects": [{"type": "sphere",
                      "center": [0, -3e6, 0]}]})",
                  "effects[0].center: found [0,-3e6,0], expected a point within 1e6"},
        SceneCase{"LongChain",
                  R"({"system": {"type": "chain", "particles": 50, "restLength": 9e5}})",
                  "the scene starts where a run counts as diverged: a state entry reached"},
        SceneCase{"SpringsStartTorn",
                  R"({"system": {"type": "cloth"}, "effects": [{"type": "springs",
                      "restScale": 0.01}]})",
                  "the scene starts where a run counts as diverged: 1202 spring(s) torn"},
        // Before: "particle mass must be positive" for a mass that is positive.
        SceneCase{"SubnormalMass", R"({"system": {"type": "cloth", "mass": 5e-324}})",
                  "system.mass: found 5e-324, expected a finite number from 1e-100 to 1e+100"},
        SceneCase{"OverflowingMass", R"({"system": {"type": "jelly", "mass": 1e300}})",
                  "system.mass: found 1e300, expected a finite number from 1e-100 to 1e+100"},
        SceneCase{"HugeRod", R"({"system": {"type": "double-pendulum", "length1": 1e7}})",
                  "system.length1: found 1e7, expected a finite number from 0 (exclusive) "
                  "to 1e+06"}),
    [](const ::testing::TestParamInfo<SceneCase>& info) { return info.param.label; });

}  // namespace
}  // namespace a3
