// Implicit Euler's step split over the worker threads (filling A and b, the warm start's
// products and conjugate gradients, in blocks of particles;
// tests/core/steppers/implicit_euler_test.cpp checks the solve's bits), here where threads meet:
// one solve split over two threads, and two callers that each step a cloth of their own with
// split solves at once (the workers serve one of them at a time; the other runs its loops
// itself). Each gets, bit for bit, what one thread alone gets. `make tsan` runs these under
// ThreadSanitizer, which reports a block written by two threads or a sum read before its
// worker has written it, even when the bits come out right.

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <thread>
#include <vector>

#include "a3/preconditioner.h"
#include "parallel/parallel_for.h"
#include "steppers/implicit_euler.h"
#include "systems/cloth_system.h"
#include "thread_limit.h"

namespace a3 {
namespace {

// 50 x 50 = 2,500 particles: just enough for two blocks of at least 1,200 each. With
// `clips`, besides the corners of row 0, every other particle of rows 30 and 31 is pinned:
// particles there sit beside several pins, on both sides of where the two threads' rows meet
// (particle 1,536, in row 30), and the pins swing.
ClothParams cloth(bool triangles, bool clips = false) {
  ClothParams p;
  p.n = 50;
  if (clips) {
    std::vector<std::array<int, 2>> pins = {{0, 0}, {0, p.n - 1}};
    for (int row : {30, 31})
      for (int column = row % 2; column < p.n; column += 2) pins.push_back({row, column});
    p.pins = pins;
  }
  return triangles ? withTriangles(p) : p;
}

// The state after `steps` steps of implicit Euler at 1/60; with `swinging`, the pins swing
// (their prescribed Δv moves to the right-hand side).
State run(const ClothParams& params, Preconditioner pre, int steps, bool swinging = false) {
  ClothSystem sys(params);
  if (swinging) sys.swing().start(0.0);
  ImplicitEuler stepper;
  stepper.setPreconditioner(pre);
  for (int k = 0; k < steps; ++k) stepper.takeStep(sys, 1.0 / 60.0);
  return sys.state();
}

struct Case {
  bool triangles;
  Preconditioner pre;
  bool clips = false;
};
const Case kCases[] = {{false, Preconditioner::kBlockJacobi},
                       {true, Preconditioner::kMultigrid},
                       {false, Preconditioner::kBlockJacobi, true}};
constexpr int kSteps = 3;

State onOneThread(const Case& c) {
  const ThreadLimit limit(1);
  return run(cloth(c.triangles, c.clips), c.pre, kSteps, c.clips);
}

TEST(SplitSolve, TwoThreadsGiveTheBitsOfOne) {
  for (const Case& c : kCases) {
    const State one = onOneThread(c);
    const ThreadLimit limit(2);
    const std::uint64_t before = splitLoops();
    const State two = run(cloth(c.triangles, c.clips), c.pre, kSteps, c.clips);
    EXPECT_GT(splitLoops(), before) << "the step split";
    EXPECT_EQ((one.array() != two.array()).count(), 0) << toString(c.pre);
  }
}

TEST(SplitSolve, TwoCallersAtOnceEachGetTheBitsOfOneThread) {
  for (const Case& c : kCases) {
    const State one = onOneThread(c);
    const ThreadLimit limit(2);
    std::atomic<int> arrived{0};
    std::vector<State> got(2);
    std::vector<std::thread> callers;
    for (int k = 0; k < 2; ++k)
      callers.emplace_back([&, k] {
        arrived.fetch_add(1);
        while (arrived.load() < 2) std::this_thread::yield();
        got[k] = run(cloth(c.triangles, c.clips), c.pre, kSteps, c.clips);
      });
    for (std::thread& t : callers) t.join();
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ((one.array() != got[k].array()).count(), 0)
          << "caller " << k << ", " << toString(c.pre);
    }
  }
}

}  // namespace
}  // namespace a3
