// a3-headless as a user runs it: good runs, CSV output, and every bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "run_command.h"

namespace {

using a3::test::Result;
using a3::test::slurp;

Result run(const std::string& args) {
  return a3::test::runCommand(std::string(A3_HEADLESS) + " " + args);
}

std::string tmp(const std::string& name) { return a3::test::tmpPath(name); }

struct BadCase {
  const char* label;
  const char* args;
  const char* mustSay;  // a fragment the one-line message must contain
  friend void PrintTo(const BadCase& c, std::ostream* os) { *os << "a3-headless " << c.args; }
};

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ExitsTwoWithAClearMessage) {
  const BadCase c = GetParam();
  const Result r = run(c.args);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(c.mustSay), std::string::npos) << r.out;
  if (std::string(c.args).find("nan") == std::string::npos) {
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInput,
    ::testing::Values(
        BadCase{"UnknownSolver", "q 0.01 --steps 1", "unknown solver 'q'; expected one of e"},
        BadCase{"LongSolver", "rk 0.01 --steps 1", "unknown solver 'rk'"},
        BadCase{"MissingSolver", "--steps 1", "solver is required"},
        BadCase{"StepNotANumber", "r abc --steps 1", "stepsize 'abc' is not a number"},
        BadCase{"StepTrailingJunk", "r 0.01x --steps 1", "is not a number"},
        BadCase{"StepZero", "r 0 --steps 1", "stepsize '0' is not positive"},
        BadCase{"StepNegative", "r -0.01 --steps 1", "not positive"},
        BadCase{"StepNaN", "r nan --steps 1", "stepsize 'nan' is not finite"},
        BadCase{"StepInf", "r inf --steps 1", "stepsize 'inf' is not finite"},
        BadCase{"UnknownSystem", "r --system blob --steps 1",
                "unknown system 'blob'; expected one of simple"},
        BadCase{"ClothTooSmall", "r --size 1 --steps 1", "cloth grid must be an integer from 2"},
        BadCase{"SizeGarbage", "r --size big --steps 1", "neither a cloth grid size"},
        BadCase{"NegativeSteps", "r --steps -5", "is negative"},
        BadCase{"StepsNotANumber", "r --steps many", "--steps"},
        BadCase{"StepsAndUntil", "r --steps 3 --until 1", "excludes"},
        BadCase{"NegativeUntil", "r --until -1", "--until must be"},
        BadCase{"EveryZero", "r --steps 3 --every 0", "--every 0 is not positive"},
        BadCase{"UnwritableCsv", "r --steps 3 --csv /nonexistent-dir/out.csv",
                "cannot write CSV file '/nonexistent-dir/out.csv'"},
        BadCase{"UnknownPreconditioner", "i --steps 1 --preconditioner ilu",
                "--preconditioner must be one of block-jacobi, multigrid; found 'ilu'"},
        BadCase{"EmptyPreconditioner", "i --steps 1 --preconditioner ''", "--preconditioner"},
        BadCase{"SubstepsZero", "x --steps 1 --substeps 0", "--substeps 0 is not positive"},
        BadCase{"SubstepsNotANumber", "x --steps 1 --substeps many", "--substeps"},
        BadCase{"SubstepsTooMany", "x --steps 1 --substeps 1001", "from 1 to 1000"},
        BadCase{"IterationsFraction", "x --steps 1 --iterations 2.5", "--iterations"},
        BadCase{"UnknownOption", "r --frobnicate", "frobnicate"}),
    [](const auto& info) { return std::string(info.param.label); });

TEST(Cli, HelpListsEverySolverAndSystem) {
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"Euler", "Trapezoidal", "RK4", "cloth", "pendulum", "--csv", "--every"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(Cli, SummaryLineNamesTheRun) {
  const Result r = run("r 0.01 --system chain --until 1");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("system=chain solver=r (RK4) h=0.01 steps=100 t=1 wall="), std::string::npos)
      << r.out;
}

TEST(Cli, CsvHasHeaderOneRowPerParticlePerRecordedStepAndFullPrecision) {
  const std::string path = tmp("cloth.csv");
  const Result r = run("t 0.001 --system cloth --size 4 --steps 10 --every 5 --csv " + path);
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream in(slurp(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,t,particle,x,y,z,vx,vy,vz");
  int rows = 0;
  std::set<long> steps;
  while (std::getline(in, line)) {
    ++rows;
    long step = -1;
    double t = 0;
    int particle = -1;
    ASSERT_EQ(std::sscanf(line.c_str(), "%ld,%lf,%d", &step, &t, &particle), 3) << line;
    steps.insert(step);
    EXPECT_NEAR(t, step * 0.001, 1e-12);
  }
  EXPECT_EQ(steps, (std::set<long>{0, 5, 10}));
  EXPECT_EQ(rows, 3 * 16);  // 16 particles, pinned ones included
  // %.17g: 1e-3 * 5 prints with 17 significant digits where it needs them.
  EXPECT_NE(slurp(path).find("0.0050000000000000001"), std::string::npos);
}

// --swing 1:3: the pins rest until 1 s, reach d = A = 0.6 along z half a period in (2 s), and
// rest again from 3 s (the period the stop falls in ends there): measurable without a window.
TEST(Cli, SwingFromTheCommandLineMovesThePinsOnSchedule) {
  const std::string path = tmp("swing.csv");
  const Result r = run("r 0.01 --size 4 --swing 1:3 --until 4 --every 50 --csv " + path);
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream in(slurp(path));
  std::string line;
  std::getline(in, line);
  std::map<long, double> z;  // particle 0 (a pinned corner) at every recorded step
  while (std::getline(in, line)) {
    long step = -1;
    double t = 0, x = 0, y = 0, zk = 0;
    int particle = -1;
    ASSERT_EQ(
        std::sscanf(line.c_str(), "%ld,%lf,%d,%lf,%lf,%lf", &step, &t, &particle, &x, &y, &zk), 6)
        << line;
    if (particle == 0) z[step] = zk;
  }
  EXPECT_EQ(z.at(50), 0.0);            // 0.5 s
  EXPECT_NEAR(z.at(150), 0.3, 1e-12);  // 1.5 s: A (1 - cos(pi / 2)) / 2
  EXPECT_NEAR(z.at(200), 0.6, 1e-12);  // 2 s
  EXPECT_NEAR(z.at(300), 0.0, 1e-12);  // 3 s
  EXPECT_EQ(z.at(350), 0.0);           // 3.5 s
}

TEST(Cli, SimpleSystemCsvHasPositionsOnly) {
  const std::string path = tmp("simple.csv");
  ASSERT_EQ(run("e 0.1 --system simple --steps 2 --csv " + path).status, 0);
  std::istringstream in(slurp(path));
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "step,t,particle,x,y,z");
}

TEST(Cli, DivergenceExitsThreeWithStepTimeAndAdviceAndNoNaNs) {
  const std::string path = tmp("diverged.csv");
  const Result r = run("e 0.05 --system cloth --until 100 --csv " + path);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("diverged at step "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(t = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("smaller step"), std::string::npos) << r.out;
  const std::string csv = slurp(path);
  EXPECT_GT(csv.size(), 100u);
  for (const char* bad : {"nan", "inf", "NaN", "Inf"})
    EXPECT_EQ(csv.find(bad), std::string::npos) << bad;
}

// --- the stability solvers (i, a, v) ---

TEST(CliStability, SolversNeedingAMechanicalSystemRefuseOthersWithExitTwo) {
  for (const char* s : {"i", "v"}) {
    const Result r = run(std::string(s) + " --system simple --steps 3");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find(std::string("solver ") + s + " ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("needs a mechanical system"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("system 'simple' is not one"), std::string::npos) << r.out;
  }
}

TEST(CliStability, HelpListsTheNewSolversAndTol) {
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"ImplicitEuler", "RK45", "SymplecticEuler", "--tol"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(CliStability, TolMustBeBetweenZeroAndOne) {
  for (const char* tol : {"0", "-1e-6", "1", "nan"}) {
    const Result r = run(std::string("a --steps 1 --tol ") + tol);
    EXPECT_EQ(r.status, 2) << tol << ": " << r.out;
    EXPECT_NE(r.out.find("--tol"), std::string::npos) << r.out;
  }
  EXPECT_EQ(run("a 0.01 --system chain --until 1 --tol 1e-9").status, 0);
}

TEST(CliStability, EveryNewSolverRunsTheDefaultClothAtItsDefaultStep) {
  for (const char* s : {"i", "a", "v"}) {
    const Result r = run(std::string(s) + " --system cloth --until 2");
    EXPECT_EQ(r.status, 0) << s << ": " << r.out;
    EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  }
}

// The stiff cloth: the default cloth with spring constants 100 times the default.
TEST(CliStability, StiffClothDivergesUnderEulerAndTrapezoidalWithExitThree) {
  for (const char* s : {"e", "t"}) {
    const std::string path = tmp(std::string("stiff-") + s + ".csv");
    const Result r = run(std::string(s) +
                         " 0.0333333333333333 --system stiff-cloth --until 20 "
                         "--csv " +
                         path);
    EXPECT_EQ(r.status, 3) << s << ": " << r.out;
    EXPECT_NE(r.out.find("diverged at step "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("smaller step"), std::string::npos) << r.out;
    const std::string csv = slurp(path);
    for (const char* bad : {"nan", "inf", "NaN", "Inf"})
      EXPECT_EQ(csv.find(bad), std::string::npos) << bad;
  }
}

TEST(CliStability, StiffClothRunsUnderImplicitEulerAtAFrameStep) {
  const Result r = run("i 0.0333333333333333 --system stiff-cloth --until 20");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
}

// Implicit Euler's preconditioner: the scene's own (multigrid on the triangle scenes from
// n = 48, as their printed scene says, and block Jacobi below and elsewhere), unless
// --preconditioner says otherwise; named in the summary line.
TEST(Cli, ImplicitEulerUsesTheScenesPreconditionerUnlessToldOtherwise) {
  struct Case {
    std::string args, says;
  } cases[] = {
      {"i --system cloth --steps 3", "preconditioner=block-jacobi"},
      {"i --system cloth-bw --steps 3", "preconditioner=block-jacobi"},
      {"i --system cloth-bw --size 48 --steps 3", "preconditioner=multigrid"},
      {"i --system flag-bw --size 48 --steps 3", "preconditioner=multigrid"},
      {"i --system cloth-bw --size 48 --steps 3 --preconditioner block-jacobi",
       "preconditioner=block-jacobi"},
      {"i --system cloth-bw --steps 3 --preconditioner multigrid", "preconditioner=multigrid"},
      {"i --system cloth --steps 3 --preconditioner multigrid", "preconditioner=multigrid"},
  };
  for (const Case& c : cases) {
    const Result r = run(c.args);
    ASSERT_EQ(r.status, 0) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.args << ": " << r.out;
  }
  // A scene file's own, read back from the printed scene.
  const std::string path = tmp("cloth-bw-48.json");
  const Result printed = run("i --system cloth-bw --size 48 --print-scene");
  ASSERT_EQ(printed.status, 0) << printed.out;
  EXPECT_NE(printed.out.find("\"preconditioner\": \"multigrid\""), std::string::npos)
      << printed.out;
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(printed.out.c_str(), f);
    std::fclose(f);
  }
  const Result fromFile = run("i --scene " + path + " --steps 3");
  ASSERT_EQ(fromFile.status, 0) << fromFile.out;
  EXPECT_NE(fromFile.out.find("preconditioner=multigrid"), std::string::npos) << fromFile.out;
  // Only implicit Euler has one: another solver's line names none, and takes the option.
  const Result rk4 = run("r --system cloth --steps 3 --preconditioner multigrid");
  ASSERT_EQ(rk4.status, 0) << rk4.out;
  EXPECT_EQ(rk4.out.find("preconditioner="), std::string::npos) << rk4.out;
}

}  // namespace
