#pragma once
// The cores this process may run on, and pinning the calling thread to one of them. On a
// virtual machine one core can run much slower than the other for minutes (another guest on
// the same physical core); a one-thread figure measured on each core in turn shows it.

#include <sched.h>

#include <vector>

namespace a3::bench {

/// The CPUs the calling thread may run on (just CPU 0 if the system will not say).
inline std::vector<int> allowedCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cores;
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) cores.push_back(c);
  if (cores.empty()) cores.push_back(0);
  return cores;
}

/// Runs the calling thread on CPU `cpu` only, for the object's lifetime. Threads the calling
/// thread creates meanwhile inherit the pin: start the worker threads (a3::startWorkers) before
/// pinning.
class PinnedToCore {
 public:
  explicit PinnedToCore(int cpu) {
    CPU_ZERO(&saved_);
    if (sched_getaffinity(0, sizeof saved_, &saved_) != 0) return;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    pinned_ = sched_setaffinity(0, sizeof one, &one) == 0;
  }
  ~PinnedToCore() {
    if (pinned_) sched_setaffinity(0, sizeof saved_, &saved_);
  }
  PinnedToCore(const PinnedToCore&) = delete;
  PinnedToCore& operator=(const PinnedToCore&) = delete;

 private:
  cpu_set_t saved_;
  bool pinned_ = false;
};

}  // namespace a3::bench
