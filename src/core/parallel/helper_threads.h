#pragma once
// The process's helper threads, which share a split evaluation's ranges with the thread that
// calls it. Unlike a fork-join team, the caller never waits for a helper that has not started:
// it takes the ranges itself, one at a time, and waits only for ranges a helper already took.
// On a machine whose other cores are busy a helper may come milliseconds late; then the caller
// has done all the work, as if alone.

#include "a3/parallel.h"

namespace a3 {

/// Runs work(context, k) once for every k in [0, ranges) (ranges <= 65,535), on the calling
/// thread and on up to `threads` - 1 helper threads (started on first use, kept for the
/// process), each taking the next range not yet taken; returns once every range is done, their
/// writes visible to the caller. False, and nothing run, if another call holds the helpers (the
/// caller then runs the ranges itself). Allocates only when it starts helpers. With
/// `oneEach`, every thread takes at most one range and the caller waits for the helpers to
/// come (a first evaluation: each helper sizes its scratch, so later ones allocate nothing).
bool runOnHelpers(int ranges, int threads, void (*work)(void* context, int k), void* context,
                  bool oneEach = false);

/// Helper threads started and not asleep (spinning on the watch for a job, or running one):
/// threads of this process that the kernel may count as ready to run. Safe from any thread.
int helpersAwake();

/// Runs range(begin, end) on `threads` equal shares of [0, count) (shareBegin), taken by the
/// calling thread and the helpers as runOnHelpers has them take ranges; range(0, count) on the
/// calling thread alone when threads is 1 or another call holds the helpers.
template <class Range>
void runShares(int count, int threads, Range& range) {
  if (threads <= 1) {
    range(0, count);
    return;
  }
  struct Job {
    Range& range;
    int count, threads;
    static void run(void* context, int k) {
      const Job& job = *static_cast<const Job*>(context);
      job.range(shareBegin(job.count, k, job.threads), shareBegin(job.count, k + 1, job.threads));
    }
  } job{range, count, threads};
  if (!runOnHelpers(threads, threads, &Job::run, &job)) range(0, count);
}

}  // namespace a3
