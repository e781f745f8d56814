// Whether other programs leave the cores free: /proc/loadavg's count of runnable threads read
// right, the rule against the online cores, and the real kernel's count seen to rise when
// threads spin on every core (the choice and the evaluations then stay on one thread).

#include "parallel/core_load.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>
#include <vector>

#include "systems/cloth_system.h"
#include "parallel/thread_rates.h"
#include "thread_limit.h"

namespace a3 {
namespace {

TEST(CoreLoad, ReadsTheRunnableCountOfLoadavg) {
  EXPECT_EQ(runnableThreads("0.50 0.30 0.20 3/150 12345\n"), 3);
  EXPECT_EQ(runnableThreads("1.62 1.36 1.71 1/116 18127"), 1);
  EXPECT_EQ(runnableThreads("12.00 9.50 7.25 42/2048 99"), 42);
  EXPECT_EQ(runnableThreads("0.50  0.30  0.20  7/150 1"), 7);
  EXPECT_EQ(runnableThreads("0.50 0.30 0.20"), -1);
  EXPECT_EQ(runnableThreads("0.50 0.30 0.20 x/150 1"), -1);
  EXPECT_EQ(runnableThreads("0.50 0.30 0.20 3 150"), -1);
  EXPECT_EQ(runnableThreads(""), -1);
}

TEST(CoreLoad, TakenWhenOthersLeaveFewerCoresThanTheSplitNeeds) {
  EXPECT_FALSE(coresTakenBy(0, 2, 2));  // a quiet machine of two cores
  EXPECT_TRUE(coresTakenBy(1, 2, 2));   // one core busy: one left for two threads
  EXPECT_TRUE(coresTakenBy(2, 2, 2));
  EXPECT_FALSE(coresTakenBy(2, 4, 2));  // two of four busy: two left
  EXPECT_TRUE(coresTakenBy(3, 4, 2));
  EXPECT_FALSE(coresTakenBy(1, 4, 3));
}

// Busy threads on every online core: the kernel counts them runnable, so within a few
// readings the cores are taken: ThreadRates::choose answers serial and untimed, and a split
// evaluation of a cloth big enough for two threads runs on one. With AlwaysSplit it splits all the
// same.
TEST(CoreLoad, ThreadsSpinningOnEveryCoreTakeThem) {
  std::ifstream loadavg("/proc/loadavg");
  if (!loadavg) GTEST_SKIP() << "no /proc/loadavg";
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  ASSERT_GE(online, 1);
  if (online > 64) GTEST_SKIP() << online << " cores: too many to keep busy in a test";
  std::atomic<bool> stop{false};
  std::vector<std::thread> spinners;
  for (long k = 0; k < online; ++k)
    spinners.emplace_back([&stop] {
      volatile unsigned long spin = 0;
      while (!stop.load(std::memory_order_relaxed)) spin = spin + 1;
    });
  bool free = true;
  const auto t0 = std::chrono::steady_clock::now();
  while (free && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2)) {
    free = coresFreeFor(2);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_FALSE(free) << "the cores still count as free after 2 s of " << online
                     << " spinning threads";

  // The choice runs serial evaluations, untimed, and leaves its schedule where it was.
  ThreadRates rates;
  for (int k = 0; k < 8; ++k) {
    const ThreadRates::Choice c = rates.choose(2);
    EXPECT_FALSE(c.split) << "choice " << k;
    EXPECT_FALSE(c.measure) << "choice " << k;
  }

  const ThreadLimit limit(2);
  ClothParams p = ClothParams::classic();
  p.n = 64;  // 4,096 particles: enough for two threads
  const ClothSystem cloth(p);
  State f;
  for (int k = 0; k < 8; ++k) {
    cloth.evalF(cloth.state(), 0.0, f);
    EXPECT_EQ(cloth.lastRangeCount(), 1) << "evaluation " << k;
  }
  {
    const AlwaysSplit split;
    EXPECT_TRUE(coresFreeFor(2));
    cloth.evalF(cloth.state(), 0.0, f);
    EXPECT_EQ(cloth.lastRangeCount(), 2);
  }
  stop.store(true);
  for (std::thread& t : spinners) t.join();
}

}  // namespace
}  // namespace a3
