#pragma once
// Sets the thread limit (and whether evaluations split whenever it allows, or ignore other
// programs) for one scope and restores it after.

#include "a3/core_load.h"
#include "a3/parallel.h"

namespace a3 {

class ThreadLimit {
 public:
  explicit ThreadLimit(int n) : before_(threadCount()) { setThreadCount(n); }
  ~ThreadLimit() { setThreadCount(before_); }
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  int before_;
};

/// Every evaluation splits when the limit allows, whatever splitting is measured to cost (tests
/// of the split itself).
class AlwaysSplit {
 public:
  AlwaysSplit() : before_(alwaysSplit()) { setAlwaysSplit(true); }
  ~AlwaysSplit() { setAlwaysSplit(before_); }
  AlwaysSplit(const AlwaysSplit&) = delete;
  AlwaysSplit& operator=(const AlwaysSplit&) = delete;

 private:
  bool before_;
};

/// The cores count as free whatever else the machine runs (core_load.h): tests of the timed
/// choice in real evaluations, which a busy machine would keep on one thread.
class IgnoreLoad {
 public:
  IgnoreLoad() : before_(ignoresLoad()) { setIgnoresLoad(true); }
  ~IgnoreLoad() { setIgnoresLoad(before_); }
  IgnoreLoad(const IgnoreLoad&) = delete;
  IgnoreLoad& operator=(const IgnoreLoad&) = delete;

 private:
  bool before_;
};

}  // namespace a3
