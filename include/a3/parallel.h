#pragma once
// How many threads a3 may use: the calling thread alone unless the user asks for more.

namespace a3 {

/// The most threads a3 uses, whatever is asked for.
constexpr int kMaxThreads = 64;

/// Threads a system's evaluation and implicit Euler's solve may use, in [1, kMaxThreads].
/// Default: the A3_THREADS environment variable when it holds a whole number of at least 1,
/// else 1. Any count gives the same results, bit for bit. Safe to read and set from any thread.
int threadCount();
/// Sets the count (clamped to [1, kMaxThreads]). The worker threads it asks for start when the
/// next system is finalized (or, failing that, at the first loop that splits).
void setThreadCount(int n);

}  // namespace a3
