#pragma once
// The calling thread's processor time: what the benchmarks quote (another process on the
// other core does not count, a descheduled thread does not either).

#include <ctime>

namespace a3::bench {

/// Seconds of processor time the calling thread has used.
inline double threadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

}  // namespace a3::bench
