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
  ThreadRates(const ThreadRates&) = delete;
  ThreadRates& operator=(const ThreadRates&) = delete;

  /// Cuts [0, n) into `threads` (<= kMaxThreads) ranges [cut_k, cut_{k+1}), cut_0 = 0 and
  /// cut_threads = n, in proportion to the threads' rates (equal shares until each is measured;
  /// a new number of threads starts measuring afresh).
  void cut(int n, int threads, int* cut);
  /// Range k of `threads` took `seconds` for `particles` particles.
  void record(int k, int threads, int particles, double seconds);

 private:
  std::atomic<int> threads_{0};  ///< the team size the rates were measured for
  std::array<std::atomic<double>, kMaxThreads> rate_{};
};

}  // namespace a3
