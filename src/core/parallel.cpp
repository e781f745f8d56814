#include "a3/parallel.h"

#include <algorithm>
#include <cstdlib>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace a3 {

namespace {
int initialThreads() {
  if (const char* env = std::getenv("A3_THREADS")) {
    const int n = std::atoi(env);
    if (n >= 1) return n;
  }
#ifdef _OPENMP
  return std::max(1, omp_get_max_threads());
#else
  return 1;
#endif
}

int& limit() {
  static int n = initialThreads();
  return n;
}
}  // namespace

int threadCount() { return limit(); }

void setThreadCount(int n) { limit() = std::max(1, n); }

int threadsFor(long work, long minPerThread) {
  const long byWork = minPerThread > 0 ? work / minPerThread : work;
  return static_cast<int>(std::clamp<long>(byWork, 1, threadCount()));
}

}  // namespace a3
