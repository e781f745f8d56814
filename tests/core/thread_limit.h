#pragma once
// Sets the thread count for one scope and restores it after.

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

}  // namespace a3
