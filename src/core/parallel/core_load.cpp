#include "parallel/core_load.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <climits>
#include <cstdlib>

#include "a3/parallel.h"
#include "parallel/helper_threads.h"

namespace a3 {

namespace {
using Clock = std::chrono::steady_clock;
constexpr auto kRelaxed = std::memory_order_relaxed;
constexpr Clock::rep kSampleEvery =
    std::chrono::duration_cast<Clock::duration>(std::chrono::milliseconds(2)).count();
constexpr int kSamples = 4;

// Other threads ready to run: the kernel's count less the caller and the awake helpers; 0 where
// the count cannot be read. Open, read, close: no allocation.
int readOthers() {
  const int fd = ::open("/proc/loadavg", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char text[128];
  const ssize_t got = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  if (got <= 0) return 0;
  text[got] = '\0';
  const int running = runnableThreads(text);
  return running < 0 ? 0 : std::max(0, running - 1 - helpersAwake());
}

int onlineCores() {
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n >= 1 ? static_cast<int>(std::min<long>(n, INT_MAX)) : 1;
}

// The last kSamples readings (0 until read: free) and when the next is due.
struct Readings {
  std::atomic<Clock::rep> due{0};
  std::atomic<unsigned> next{0};
  std::array<std::atomic<int>, kSamples> others{};
};
Readings& readings() {
  static Readings r;
  return r;
}

std::atomic<bool> gIgnoresLoad{false};
}  // namespace

bool ignoresLoad() { return gIgnoresLoad.load(kRelaxed); }

void setIgnoresLoad(bool ignore) { gIgnoresLoad.store(ignore, kRelaxed); }

int runnableThreads(const char* loadavg) {
  // "0.50 0.30 0.20 3/150 12345": skip three fields, read R of "R/T".
  const char* p = loadavg;
  for (int field = 0; field < 3; ++field) {
    while (*p == ' ') ++p;
    if (*p == '\0') return -1;
    while (*p != ' ' && *p != '\0') ++p;
  }
  char* end = nullptr;
  const long running = std::strtol(p, &end, 10);
  if (end == p || *end != '/' || running < 0 || running > INT_MAX) return -1;
  return static_cast<int>(running);
}

bool coresFreeFor(int threads) {
  if (alwaysSplit() || ignoresLoad()) return true;
  Readings& r = readings();
  const Clock::rep now = Clock::now().time_since_epoch().count();
  Clock::rep due = r.due.load(kRelaxed);
  // One caller takes the reading that is due; the others use the last ones.
  if (now >= due && r.due.compare_exchange_strong(due, now + kSampleEvery, kRelaxed))
    r.others[r.next.fetch_add(1, kRelaxed) % kSamples].store(readOthers(), kRelaxed);
  int least = INT_MAX;
  for (const std::atomic<int>& others : r.others) least = std::min(least, others.load(kRelaxed));
  static const int online = onlineCores();
  return !coresTakenBy(least, online, threads);
}

}  // namespace a3
