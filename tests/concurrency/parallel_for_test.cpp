// parallelFor's contract beyond the same bits: every block runs once, and an exception thrown
// in a block, on a worker as on the caller, reaches the caller once the loop has ended, and
// the workers stay usable.

#include "parallel/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <new>
#include <thread>
#include <vector>

#include "thread_limit.h"

namespace a3 {
namespace {

TEST(ParallelFor, EveryItemRunsOnceOnTwoThreads) {
  const ThreadLimit limit(2);
  startWorkers();
  std::vector<std::atomic<int>> runs(10000);
  for (int round = 0; round < 50; ++round)
    parallelFor(10000, 100, [&](int begin, int end) {
      for (int k = begin; k < end; ++k) runs[k].fetch_add(1, std::memory_order_relaxed);
    });
  for (const std::atomic<int>& r : runs) ASSERT_EQ(r.load(), 50);
}

TEST(ParallelFor, AnAllocationFailureInAnyBlockReachesTheCaller) {
  const ThreadLimit limit(2);
  startWorkers();
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> onWorker{0};
  // The odd blocks throw, whichever thread takes them: the failure is a worker's or the
  // caller's; the loop must still end, and rethrow one of them. Each block sleeps a little, so
  // that the worker wakes and takes some even on a busy machine; the rounds go on (within a
  // bound) until a worker's block has thrown.
  std::atomic<int> thrownOnWorker{0};
  for (int round = 0; round < 200 || (thrownOnWorker.load() == 0 && round < 5000); ++round) {
    std::atomic<int> ended{0};
    EXPECT_THROW(parallelFor(64, 1,
                             [&](int begin, int) {
                               std::this_thread::sleep_for(std::chrono::microseconds(5));
                               ended.fetch_add(1);
                               const bool worker = std::this_thread::get_id() != caller;
                               if (worker) onWorker.fetch_add(1);
                               if (begin % 2 == 1) {
                                 if (worker) thrownOnWorker.fetch_add(1);
                                 throw std::bad_alloc();
                               }
                             }),
                 std::bad_alloc);
    EXPECT_EQ(ended.load(), 64) << "every block ran, also after the first failure";
  }
  EXPECT_GT(thrownOnWorker.load(), 0) << "no worker's block threw: nothing was tested";
  EXPECT_GT(onWorker.load(), 0) << "the worker took no block: nothing was tested";
  // The workers still run loops.
  std::atomic<int> sum{0};
  parallelFor(1000, 10, [&](int begin, int end) { sum.fetch_add(end - begin); });
  EXPECT_EQ(sum.load(), 1000);
}

}  // namespace
}  // namespace a3
