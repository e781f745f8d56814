#pragma once
// How fast each thread of a split evaluation works, learned over the evaluations, and the cut
// of the particles that follows from it.

#include <array>
#include <atomic>

#include "a3/parallel.h"

namespace a3 {

/// Particles per second of work of each thread of a split evaluation, smoothed: cores are not
/// always equally fast (another process, a shared core), so the particles are cut in proportion.
/// The rates choose only where the particles are cut, never the forces (those are the same
/// bits however they are cut), so evaluations running at once may share one ThreadRates: every
/// rate is a relaxed atomic, an update another evaluation overwrites is merely lost, and each
/// cut is computed from one reading of the rates.
class ThreadRates {
 public:
  ThreadRates() = default;
  /// A moved system learns its threads' rates afresh (they are a hint, not a result).
  ThreadRates(ThreadRates&&) noexcept {}
  ThreadRates& operator=(ThreadRates&&) noexcept {
    threads_.store(0, std::memory_order_relaxed);
    ranges_.store(1, std::memory_order_relaxed);
    return *this;
  }

  /// Cuts [0, n) into `threads` (<= kMaxThreads) ranges [cut_k, cut_{k+1}), cut_0 = 0 and
  /// cut_threads = n, in proportion to the threads' rates (equal shares until each is measured;
  /// a new number of threads starts measuring afresh).
  void cut(int n, int threads, int* cut);
  /// Range k of `threads` took `seconds` for `particles` particles.
  void record(int k, int threads, int particles, double seconds);
  /// The number of ranges the last evaluation used (1: it did not split); tests read it.
  void setRanges(int ranges) { ranges_.store(ranges, std::memory_order_relaxed); }
  int ranges() const { return ranges_.load(std::memory_order_relaxed); }

 private:
  std::atomic<int> threads_{0};  ///< the team size the rates were measured for
  std::array<std::atomic<double>, kMaxThreads> rate_{};
  std::atomic<int> ranges_{1};
};

}  // namespace a3
