#pragma once
// Sets the thread limit (and whether evaluations split whenever it allows, or ignore other
// programs) for one scope and restores it after.

#include "parallel/core_load.h"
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

/// A global setting (read by Get, written by Set) changed for one scope and restored after.
template <bool (*Get)(), void (*Set)(bool)>
class ScopedSetting {
 public:
  explicit ScopedSetting(bool value) : before_(Get()) { Set(value); }
  ~ScopedSetting() { Set(before_); }
  ScopedSetting(const ScopedSetting&) = delete;
  ScopedSetting& operator=(const ScopedSetting&) = delete;

 private:
  bool before_;
};

/// Every evaluation splits when the limit allows, whatever splitting is measured to cost (tests
/// of the split itself).
class AlwaysSplit : public ScopedSetting<alwaysSplit, setAlwaysSplit> {
 public:
  AlwaysSplit() : ScopedSetting(true) {}
};

/// The cores count as free whatever else the machine runs (core_load.h): tests of the timed
/// choice, which a busy machine would keep on one thread.
class IgnoreLoad : public ScopedSetting<ignoresLoad, setIgnoresLoad> {
 public:
  IgnoreLoad() : ScopedSetting(true) {}
};

}  // namespace a3
