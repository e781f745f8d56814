#pragma once
// How many threads the force kernels may use (OpenMP; 1 when built without it).

namespace a3 {

/// The most threads one evaluation is split over, whatever the limit asks for (a split
/// evaluation keeps its per-thread bookkeeping in fixed arrays of this size).
constexpr int kMaxThreads = 64;

/// Threads a kernel may use at most, in [1, kMaxThreads]. Default: the A3_THREADS environment
/// variable if set, else OpenMP's default (OMP_NUM_THREADS, or the number of cores). Safe to
/// read and set from any thread.
int threadCount();
/// Sets the limit (clamped to [1, kMaxThreads]); 1 makes every kernel serial.
void setThreadCount(int n);

/// Whether an evaluation splits whenever threadsFor allows (true), or only when splitting is
/// measured to pay (false, the default: see ThreadRates::choose). Tests of the split itself
/// set it. Safe to read and set from any thread.
bool alwaysSplit();
void setAlwaysSplit(bool always);

/// Threads worth using for `work` items when one thread should get at least `minPerThread`
/// of them (threads cost a few microseconds to wake): 1 for small systems.
int threadsFor(long work, long minPerThread);
/// Particles one thread should get at least before a second thread pays for its wake-up (on
/// the cloth, two threads break even at about 2,000 particles): the threshold of a split
/// evaluation and of a split conjugate-gradient iteration (which costs about as much).
constexpr long kMinParticlesPerThread = 1200;

/// Where part `part` of `parts` begins when `count` items are cut into equal shares (part
/// `parts` begins at `count`).
inline int shareBegin(int count, int part, int parts) {
  return static_cast<int>(static_cast<long>(count) * part / parts);
}

}  // namespace a3
