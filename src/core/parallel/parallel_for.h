#pragma once
// The library's one parallel loop: the blocks of a range, claimed one at a time by the calling
// thread and the worker threads.

#include <cstdint>
#include <type_traits>

#include "a3/parallel.h"

namespace a3 {

/// Starts the threadCount() - 1 worker threads, unless they run already (MechanicalSystem's
/// finalize calls it, so that a step never starts a thread, which allocates). Safe from any
/// thread.
void startWorkers();

/// The number of parallelFor calls so far that shared their blocks with the workers (tests
/// check that a loop split). Safe from any thread.
std::uint64_t splitLoops();
/// The number of blocks the worker threads have run so far. A worker sizes its scratch
/// (thread_scratch.h) in its first blocks: tests of a split step without allocation warm up
/// until the workers have taken some. Safe from any thread.
std::uint64_t workerBlocks();

/// A block size for `count` items: one block a thread, none smaller than `least` items (below
/// 2 * least items the loop stays on the calling thread). Smaller blocks would balance a busy
/// machine better, but each block of the springs re-reads the positions within reach of it and
/// each block of Jacobian rows scans every spring: two or four blocks a thread were measured
/// slower on a quiet machine.
int grainFor(int count, int least);
/// Particles a block of a system's evaluation or of implicit Euler's solve holds at least:
/// waking a worker costs about as much as a thousand particles' forces.
constexpr int kMinParticlesPerBlock = 1200;

namespace detail {
using BlockFunction = void (*)(void* context, int begin, int end);
void runBlocks(int count, int grain, BlockFunction function, void* context);
}  // namespace detail

/// Calls fn(begin, end) for the blocks [k grain, (k + 1) grain) ∩ [0, count); the calling thread
/// and the workers claim them one at a time, and the call returns once every block is done,
/// its writes visible to the caller. fn(0, count) runs once on the calling thread instead when
/// threadCount() is 1, when there is a single block, or when another parallelFor holds the
/// workers (several evaluations at once, or a loop inside a loop). So fn must give the same
/// bits however [0, count) is cut at multiples of grain. Allocates nothing once the workers
/// run. An exception thrown by fn on any thread (std::bad_alloc on a worker) ends the call
/// there, once every block has ended: the first is rethrown on the calling thread.
template <class Fn>
void parallelFor(int count, int grain, Fn&& fn) {
  using F = std::remove_reference_t<Fn>;
  detail::runBlocks(
      count, grain, [](void* f, int begin, int end) { (*static_cast<F*>(f))(begin, end); },
      const_cast<std::remove_const_t<F>*>(&fn));
}

}  // namespace a3
