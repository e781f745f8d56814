#pragma once
// Whether other programs leave this process the cores a split evaluation would use.

namespace a3 {

/// The kernel's count of threads ready to run, the R of "R/T", the fourth field of
/// /proc/loadavg's text `loadavg` (it counts the thread that reads it); -1 if the text has no
/// such field.
int runnableThreads(const char* loadavg);

/// The rule: `threads` threads of this process may each have a core unless more threads of
/// other programs (or of this one, outside its evaluation) are ready to run than the `online`
/// cores less `threads`.
constexpr bool coresTakenBy(int others, int online, int threads) {
  return others > online - threads;
}

/// Whether a split evaluation over `threads` threads may pay: true with alwaysSplit()
/// (parallel.h) or ignoresLoad(); otherwise false while the cores it would use are taken
/// (coresTakenBy). The others are the kernel's runnable threads less the caller and this process's
/// helper threads that are awake, read from /proc/loadavg at most every 2 ms (a few microseconds
/// each) by whichever thread asks first, and taken as the least of the last four readings, so that
/// a kernel thread passing through does not stop a split: a program that keeps a core busy is seen
/// within about 8 ms, one that stops as soon as it stops. Where /proc/loadavg cannot be read, the
/// cores always count as free (the split is then left to ThreadRates' timing). Allocates nothing;
/// safe to call from any thread.
bool coresFreeFor(int threads);

/// Whether coresFreeFor ignores other programs (false by default): tests of the timed choice
/// within real evaluations set it, so that what else the machine runs does not decide for them.
/// Safe to read and set from any thread.
bool ignoresLoad();
void setIgnoresLoad(bool ignore);

}  // namespace a3
