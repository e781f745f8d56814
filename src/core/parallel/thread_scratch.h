#pragma once
// Scratch memory of the calling thread, for the const evaluations that run on several threads
// at once (effect.h): nothing of one evaluation is kept in the object that runs it.

#include <array>
#include <cstddef>
#include <vector>

namespace a3 {

/// kArrays arrays of at least `count` values of type T each, the calling thread's own; each
/// Owner type has its own set, so two users never share one. They only grow, to the largest
/// count asked for on this thread, and live until the thread ends: once grown, a call allocates
/// nothing. They hold whatever the thread last wrote, and stay valid until its next call for
/// Owner. (Steppers, which step one system on one thread, keep their scratch as members
/// instead: TimeStepper::fit.)
template <class Owner, int kArrays, class T = double>
std::array<T*, kArrays> threadScratch(std::size_t count) {
  thread_local std::array<std::vector<T>, kArrays> buffers;
  std::array<T*, kArrays> out;
  for (int a = 0; a < kArrays; ++a) {
    if (buffers[a].size() < count) buffers[a].resize(count);
    out[a] = buffers[a].data();
  }
  return out;
}

}  // namespace a3
