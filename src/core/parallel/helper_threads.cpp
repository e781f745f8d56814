#include "parallel/helper_threads.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace a3 {

namespace {

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

using Clock = std::chrono::steady_clock;
// How long an idle helper keeps watching for the next job before it sleeps: long enough to
// bridge the gap between the evaluations of a step and between steps (tens of microseconds),
// short enough that an idle process soon stops taking a core from other programs.
constexpr auto kHelperSpin = std::chrono::microseconds(200);
// How long the caller spins on a range a helper took before it yields its core (the helper may
// have been preempted on this very core).
constexpr auto kCallerSpin = std::chrono::microseconds(50);

// The job word: generation (32 bits) | next range to take (16) | ranges (16). Taking a range is
// one compare-and-swap on it, so a range is taken once, and only in the generation it belongs
// to: a helper that comes late finds a newer generation or no range left.
constexpr std::uint64_t word(std::uint32_t generation, int next, int ranges) {
  return static_cast<std::uint64_t>(generation) << 32 | static_cast<std::uint64_t>(next) << 16 |
         static_cast<std::uint64_t>(ranges);
}
std::uint32_t generationOf(std::uint64_t w) { return static_cast<std::uint32_t>(w >> 32); }
int nextOf(std::uint64_t w) { return static_cast<int>(w >> 16 & 0xffff); }
int rangesOf(std::uint64_t w) { return static_cast<int>(w & 0xffff); }

class Helpers {
 public:
  ~Helpers() {
    {
      const std::lock_guard<std::mutex> lock(sleep_);
      stop_.store(true, std::memory_order_seq_cst);
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

  bool run(int ranges, int threads, void (*work)(void*, int), void* context, bool oneEach) {
    if (busy_.exchange(true, std::memory_order_acquire)) return false;
    try {
      while (static_cast<int>(threads_.size()) < threads - 1) {
        threads_.emplace_back([this, seen = generation_] { helperLoop(seen); });
        started_.fetch_add(1, std::memory_order_relaxed);
      }
    } catch (const std::exception&) {
      // No more threads to be had: the helpers there are (the caller takes what they leave).
    }
    work_ = work;
    context_ = context;
    oneEach_ = oneEach && static_cast<int>(threads_.size()) >= ranges - 1;
    done_.store(0, std::memory_order_relaxed);
    // Publishes the job (work_, context_ before it); a helper about to sleep either sees it or
    // is counted in sleepers_ (both sequentially consistent) and is woken.
    ++generation_;
    job_.store(word(generation_, 0, ranges), std::memory_order_seq_cst);
    if (sleepers_.load(std::memory_order_seq_cst) > 0) {
      { const std::lock_guard<std::mutex> lock(sleep_); }
      wake_.notify_all();
    }
    takeRanges(generation_);
    // Every range is taken; wait for those a helper is still running.
    const Clock::time_point t0 = Clock::now();
    for (int spins = 0; done_.load(std::memory_order_acquire) < ranges; ++spins) {
      relax();
      if (spins % 64 == 63 && Clock::now() - t0 > kCallerSpin) std::this_thread::yield();
    }
    busy_.store(false, std::memory_order_release);
    return true;
  }

  int awake() const {
    return std::max(
        0, started_.load(std::memory_order_relaxed) - sleepers_.load(std::memory_order_relaxed));
  }

 private:
  // Takes and runs ranges of generation g until none is left (or one, with oneEach_).
  void takeRanges(std::uint32_t g) {
    std::uint64_t w = job_.load(std::memory_order_acquire);
    while (generationOf(w) == g && nextOf(w) < rangesOf(w)) {
      if (!job_.compare_exchange_weak(w, w + (1u << 16), std::memory_order_acq_rel,
                                      std::memory_order_acquire))
        continue;
      work_(context_, nextOf(w));
      const bool once = oneEach_;
      done_.fetch_add(1, std::memory_order_release);
      if (once) return;
      w = job_.load(std::memory_order_acquire);
    }
  }

  // `seen`: the last job before the helper was started (it may start after the next one is
  // published, and must take part in that one).
  void helperLoop(std::uint32_t seen) {
    for (;;) {
      // Watch for a new job a little while, then sleep until one comes.
      const Clock::time_point t0 = Clock::now();
      std::uint64_t w = job_.load(std::memory_order_acquire);
      for (int spins = 0; generationOf(w) == seen; ++spins) {
        if (stop_.load(std::memory_order_relaxed)) return;
        relax();
        if (spins % 64 == 63 && Clock::now() - t0 > kHelperSpin) {
          std::unique_lock<std::mutex> lock(sleep_);
          sleepers_.fetch_add(1, std::memory_order_seq_cst);
          wake_.wait(lock, [&] {
            return stop_.load(std::memory_order_seq_cst) ||
                   generationOf(job_.load(std::memory_order_seq_cst)) != seen;
          });
          sleepers_.fetch_sub(1, std::memory_order_seq_cst);
          if (stop_.load(std::memory_order_relaxed)) return;
        }
        w = job_.load(std::memory_order_acquire);
      }
      seen = generationOf(w);
      takeRanges(seen);
    }
  }

  std::atomic<bool> busy_{false};  ///< a caller holds the helpers
  std::uint32_t generation_ = 0;   ///< the holder's last job (written only while held)
  std::atomic<std::uint64_t> job_{0};
  void (*work_)(void*, int) = nullptr;  ///< the job's: written before job_ is published
  void* context_ = nullptr;
  bool oneEach_ = false;
  std::atomic<int> done_{0};  ///< ranges of the current job finished
  std::atomic<bool> stop_{false};
  std::atomic<int> sleepers_{0};
  std::atomic<int> started_{0};  ///< threads_.size(), readable from any thread
  std::mutex sleep_;
  std::condition_variable wake_;
  std::vector<std::thread> threads_;  ///< grown only by the holder
};

Helpers& helpers() {
  static Helpers h;
  return h;
}

}  // namespace

int helpersAwake() { return helpers().awake(); }

bool runOnHelpers(int ranges, int threads, void (*work)(void*, int), void* context, bool oneEach) {
  return helpers().run(ranges, threads, work, context, oneEach);
}

}  // namespace a3
