#pragma once
// How fast each thread of a split evaluation works, learned over the evaluations, the cut of
// the particles that follows from it, and whether splitting pays at all.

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
    choiceThreads_.store(0, std::memory_order_relaxed);
    pendingChoice_.store(-1, std::memory_order_relaxed);
    return *this;
  }

  /// Whether one evaluation runs split, and whether (and how) its wall time is to be recorded.
  struct Choice {
    bool split = false;
    bool measure = false;  ///< record its time (the first of each kind is cold: not timed)
    bool probe = false;    ///< a sample of the kind not in use
    bool cold = false;     ///< the first split: every helper takes a range (sizes its scratch)
  };
  /// Whether the next evaluation over `threads` (> 1) threads should split or run on the
  /// calling thread alone. While other programs take the cores (coresFreeFor, core_load.h) it
  /// runs alone, untimed, and nothing below advances. Otherwise: a split waits for the ranges
  /// its helpers took, and on a machine whose cores are busy with other programs a helper can
  /// lose its core in the middle of one for a scheduler slice (milliseconds), many times an
  /// evaluation; the load check sees a busy core only after it has been busy a few milliseconds,
  /// and not a program that runs in short bursts. So both kinds are timed (wall
  /// clock; a system's evaluations by their cycles, startEvaluation below): the first four
  /// evaluations try each twice; while splitting, every split one (judged by the mean of 16)
  /// and one serial in 63 (smoothed over four); while not, every serial one and a burst
  /// of 16 split ones after 16, 32, … up to 1024 evaluations, the interval doubling every time
  /// the burst loses. Splitting stops when it is slower than the serial estimate and starts
  /// again when a burst takes at most 0.9 of it. With alwaysSplit() (parallel.h), every
  /// evaluation splits. Either kind gives the same bits.
  Choice choose(int threads);
  /// The evaluation `choose` answered `c` took `seconds` (wall clock).
  void record(Choice c, double seconds);
  /// Cycle timing, for callers that evaluate over and over with work of their own in between
  /// (a stepper's stage sums): a measured evaluation's sample is the wall time from its start
  /// to the start of the next evaluation, so that what a split leaves that work (reading the
  /// forces other cores wrote, from their caches) counts against it; unless that is over
  /// kPause times its own time (the caller paused: a frame drawn, a projection, a linear
  /// solve), when its own time is the sample. startEvaluation (at every evaluation's start,
  /// `now` in seconds of a steady clock) records the sample the last evaluation left;
  /// endEvaluation leaves this one's.
  static constexpr double kPause = 4.0;
  void startEvaluation(double now);
  void endEvaluation(Choice c, double start, double seconds);
  /// Whether evaluations currently split (tests and benchmarks read it).
  bool splitting() const { return splitting_.load(std::memory_order_relaxed); }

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

  // The split-or-not choice: relaxed atomics like the rates (an update lost to a concurrent
  // evaluation only delays a switch).
  std::atomic<int> choiceThreads_{0};  ///< the team size the estimates below were measured for
  std::atomic<long> evaluations_{0};   ///< evaluations chosen for since then
  std::atomic<bool> splitting_{true};
  std::atomic<long> nextProbe_{0};          ///< the evaluation that samples the other kind
  std::atomic<long> probeInterval_{0};      ///< evaluations between split samples, not splitting
  std::atomic<double> serialSeconds_{0.0};  ///< smoothed wall time, 0 until measured
  std::atomic<double> splitSeconds_{0.0};   ///< the mean of the last window or burst
  std::atomic<double> windowSeconds_{0.0};  ///< split times summed in the current one
  std::atomic<int> windowCount_{0};
  // The sample the last evaluation left (cycle timing): its choice (-1: none), start and time.
  std::atomic<int> pendingChoice_{-1};
  std::atomic<double> pendingStart_{0.0};
  std::atomic<double> pendingSeconds_{0.0};
};

}  // namespace a3
