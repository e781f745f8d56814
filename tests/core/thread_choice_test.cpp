// ThreadRates::choose: whether an evaluation splits over threads, from wall times that these
// tests make up (no clock is read), so the rules themselves are checked: both kinds tried
// first, splitting dropped when it is slower than one thread and sampled again at growing
// intervals, taken up again when it pays; the first split is cold (every helper takes a
// range). What the load of other programs does to it: tests/core/core_load_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "parallel/thread_rates.h"
#include "thread_limit.h"

namespace a3 {
namespace {

// The rules alone: whatever else the machine runs (a parallel ctest) does not keep choose() on
// one thread.
class ThreadChoice : public ::testing::Test {
  IgnoreLoad quiet_;
};

// Runs `count` evaluations on `rates`, each taking split or serial seconds; returns the
// indices (from 0 on this object) of the split ones.
std::vector<long> run(ThreadRates& rates, long count, double split, double serial, long& index) {
  std::vector<long> splits;
  for (long k = 0; k < count; ++k, ++index) {
    const ThreadRates::Choice c = rates.choose(2);
    if (c.split) splits.push_back(index);
    rates.record(c, c.split ? split : serial);
  }
  return splits;
}

TEST_F(ThreadChoice, TriesBothKindsFirstAndTimesEachOnceWarm) {
  ThreadRates rates;
  const bool split[] = {false, true, false, true};
  const bool measure[] = {false, false, true, true};
  for (int k = 0; k < 4; ++k) {
    const ThreadRates::Choice c = rates.choose(2);
    EXPECT_EQ(c.split, split[k]) << k;
    EXPECT_EQ(c.measure, measure[k]) << k;
    EXPECT_EQ(c.cold, k == 1) << k;
    rates.record(c, 1e-3);
  }
}

TEST_F(ThreadChoice, KeepsSplittingWhenItPaysAndTimesOneThreadEvery63) {
  // A split that pays on the mean, though one in 16 waits for a core.
  ThreadRates bursty;
  long at = 0;
  for (long k = 0; k < 1000; ++k, ++at) {
    const ThreadRates::Choice c = bursty.choose(2);
    bursty.record(c, c.split ? (at % 16 == 7 ? 4e-3 : 0.3e-3) : 1e-3);
  }
  EXPECT_TRUE(bursty.splitting());

  ThreadRates rates;
  long index = 0;
  const std::vector<long> splits = run(rates, 1000, 0.55e-3, 1e-3, index);
  EXPECT_TRUE(rates.splitting());
  // After the warm-up (evaluations 0-3), all split but one in 63.
  long serial = 0;
  for (long k = 4; k < 1000; ++k) serial += !std::binary_search(splits.begin(), splits.end(), k);
  EXPECT_EQ(serial, (1000 - 4) / 63);
}

TEST_F(ThreadChoice, StopsSplittingWhenItIsSlowerAndSamplesItAtGrowingIntervals) {
  ThreadRates rates;
  long index = 0;
  // A busy machine: a split evaluation waits for a core.
  const std::vector<long> splits = run(rates, 5000, 3e-3, 1e-3, index);
  EXPECT_FALSE(rates.splitting());
  ASSERT_GE(splits.size(), 6u);
  EXPECT_EQ(splits[0], 1);
  EXPECT_EQ(splits[1], 3);
  // Then bursts of split evaluations, 16, 32, … evaluations after the last split one, at
  // most 1024. A burst of 16 wins with a mean of at most 0.9 times the serial time, so it has lost
  // once its sum exceeds 16 × 0.9 × 1 ms: after 5 evaluations of 3 ms, where it ends.
  constexpr size_t kLost = 5;
  long gap = 8, last = 3;
  for (size_t k = 2; k < splits.size(); k += kLost) {
    gap = std::min(2 * gap, 1024L);
    EXPECT_EQ(splits[k] - last, gap) << k;
    ASSERT_LE(k + kLost, splits.size());
    EXPECT_EQ(splits[k + kLost - 1], splits[k] + long(kLost) - 1) << k;
    if (k + kLost < splits.size()) {
      EXPECT_GT(splits[k + kLost], splits[k] + long(kLost)) << k;
    }
    last = splits[k + kLost - 1];
  }
  EXPECT_LE(splits.size(), 2u + kLost * 9);
}

TEST_F(ThreadChoice, AWindowThatHasLostEndsAtOnce) {
  // Splitting pays in the warm-up and is kept; then every split takes 3 ms against 1 ms
  // serial. The window of 16 loses once its sum exceeds 16 × 1 ms: after 6 evaluations
  // (4 to 9), not 16; the next split one is a burst 32 evaluations later.
  ThreadRates rates;
  long index = 0;
  run(rates, 4, 0.5e-3, 1e-3, index);
  ASSERT_TRUE(rates.splitting());
  const std::vector<long> splits = run(rates, 60, 3e-3, 1e-3, index);
  EXPECT_FALSE(rates.splitting());
  ASSERT_GE(splits.size(), 7u);
  for (long k = 0; k < 6; ++k) EXPECT_EQ(splits[k], 4 + k);
  EXPECT_EQ(splits[6], 9 + 32);
}

TEST_F(ThreadChoice, SplitsAgainWhenTheMachineIsFree) {
  ThreadRates rates;
  long index = 0;
  run(rates, 200, 3e-3, 1e-3, index);
  ASSERT_FALSE(rates.splitting());
  // The other program ends: the next split sample is fast, and splitting resumes.
  run(rates, 1100, 0.55e-3, 1e-3, index);
  EXPECT_TRUE(rates.splitting());
  // A split that only just wins (above 0.9 of the serial time) is not taken up again.
  ThreadRates close;
  index = 0;
  run(close, 200, 3e-3, 1e-3, index);
  run(close, 2000, 0.95e-3, 1e-3, index);
  EXPECT_FALSE(close.splitting());
}

// Cycle timing: evaluations `count` on `rates` as a system makes them, each followed by the
// caller's own work (`splitGap` after a split one, `serialGap` after a serial one), on a made-up
// clock; returns how many split.
long cycles(ThreadRates& rates, long count, double split, double serial, double splitGap,
            double serialGap) {
  double now = 1.0;
  long splits = 0;
  for (long k = 0; k < count; ++k) {
    rates.startEvaluation(now);
    const ThreadRates::Choice c = rates.choose(2);
    const double own = c.split ? split : serial;
    rates.endEvaluation(c, now, own);
    splits += c.split;
    now += own + (c.split ? splitGap : serialGap);
  }
  return splits;
}

TEST_F(ThreadChoice, CycleTimingCountsWhatASplitLeavesTheCaller) {
  // A split evaluation takes half a serial one, but the caller's work after it (reading the
  // forces from the other core's cache) takes 0.7 ms instead of 0.1: the cycle, 1.2 against
  // 1.1 ms, says splitting does not pay, where the evaluations alone would say it does.
  ThreadRates slow;
  const long slowSplits = cycles(slow, 2000, 0.5e-3, 1e-3, 0.7e-3, 0.1e-3);
  EXPECT_FALSE(slow.splitting());
  EXPECT_LT(slowSplits, 2000 / 10);
  // The same cost of the work after it either way: the split's gain stands.
  ThreadRates fast;
  cycles(fast, 2000, 0.5e-3, 1e-3, 0.2e-3, 0.2e-3);
  EXPECT_TRUE(fast.splitting());
  // A pause after every evaluation (a gap over kPause times the evaluation: a frame drawn, a
  // linear solve) leaves the evaluation's own time as its sample, and the split's gain stands.
  ThreadRates paused;
  cycles(paused, 2000, 0.5e-3, 1e-3, 20e-3, 5e-3);
  EXPECT_TRUE(paused.splitting());
}

TEST_F(ThreadChoice, AlwaysSplitSplitsEveryEvaluation) {
  const AlwaysSplit always;
  ThreadRates rates;
  long index = 0;
  EXPECT_EQ(run(rates, 100, 3e-3, 1e-3, index).size(), 100u);
}

TEST_F(ThreadChoice, ANewThreadCountStartsAfresh) {
  ThreadRates rates;
  long index = 0;
  run(rates, 200, 3e-3, 1e-3, index);
  ASSERT_FALSE(rates.splitting());
  EXPECT_FALSE(rates.choose(3).split);  // the warm-up again: serial, then split
  EXPECT_TRUE(rates.choose(3).split);
}

}  // namespace
}  // namespace a3
