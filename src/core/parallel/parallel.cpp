#include "a3/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace a3 {

namespace {
int clampThreads(int n) { return std::clamp(n, 1, kMaxThreads); }

int initialThreads() {
  if (const char* env = std::getenv("A3_THREADS")) {
    const int n = std::atoi(env);
    if (n >= 1) return clampThreads(n);
  }
#ifdef _OPENMP
  return clampThreads(omp_get_max_threads());
#else
  return 1;
#endif
}

// Relaxed: the limit orders nothing else, it only has to be read whole while another thread
// sets it.
std::atomic<int>& limit() {
  static std::atomic<int> n{initialThreads()};
  return n;
}
std::atomic<bool> gAlwaysSplit{false};
}  // namespace

bool alwaysSplit() { return gAlwaysSplit.load(std::memory_order_relaxed); }

void setAlwaysSplit(bool always) { gAlwaysSplit.store(always, std::memory_order_relaxed); }

int threadCount() { return limit().load(std::memory_order_relaxed); }

void setThreadCount(int n) { limit().store(clampThreads(n), std::memory_order_relaxed); }

int threadsFor(long work, long minPerThread) {
  const long byWork = minPerThread > 0 ? work / minPerThread : work;
  return static_cast<int>(std::clamp<long>(byWork, 1, threadCount()));
}

}  // namespace a3
