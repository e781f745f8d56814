#include "parallel/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace a3 {

namespace {

int clampThreads(int n) { return std::clamp(n, 1, kMaxThreads); }

int initialThreads() {
  const char* env = std::getenv("A3_THREADS");
  if (!env) return 1;
  char* end = nullptr;
  const long n = std::strtol(env, &end, 10);
  return end != env && *end == '\0' && n >= 1
             ? clampThreads(static_cast<int>(std::min<long>(n, kMaxThreads)))
             : 1;
}

// Relaxed: the count orders nothing else; it only has to be read whole while another thread
// sets it.
std::atomic<int>& limit() {
  static std::atomic<int> n{initialThreads()};
  return n;
}

// A spinning thread's pause: it lets the core's other hardware thread run and saves power.
void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

std::atomic<std::uint64_t> gSplitLoops{0};
std::atomic<std::uint64_t> gWorkerBlocks{0};

// One job at a time: its blocks are claimed through one word, the job's generation (high 32
// bits), the next block (16 bits) and the number of blocks (16 bits), so that a worker claims
// a block of the job it saw or none: a claim that succeeds belongs to an unfinished job, whose
// fields stay as published until its caller has seen every block done.
class Workers {
 public:
  static Workers& get() {
    static Workers* workers = new Workers;  // never destroyed: workers outlive static objects
    return *workers;
  }

  void start(int threads) {
    const std::lock_guard<std::mutex> lock(startLock_);
    while (static_cast<int>(threads_.size()) < threads - 1) {
      const int id = static_cast<int>(threads_.size());
      // A thread the system refuses (a process limit) leaves fewer workers: the caller claims
      // the blocks they would have taken, with the same bits.
      try {
        threads_.emplace_back([this, id] { work(id); });
      } catch (const std::system_error&) {
        return;
      }
    }
  }

  // False, and nothing run, when another call holds the workers.
  bool run(int count, int grain, detail::BlockFunction function, void* context, int blocks,
           int threads) {
    if (busy_.exchange(true, std::memory_order_acquire)) return false;
    function_ = function;
    context_ = context;
    count_ = count;
    grain_ = grain;
    participants_ = threads - 1;
    done_.store(0, std::memory_order_relaxed);
    generation_ = generation_ + 1;
    job_.store(std::uint64_t(generation_) << 32 | std::uint64_t(blocks), std::memory_order_seq_cst);
    if (sleeping_.load(std::memory_order_seq_cst) > 0) {
      { const std::lock_guard<std::mutex> lock(sleepLock_); }
      wake_.notify_all();
    }
    claim(generation_);
    // Wait for the blocks a worker took; yield the core after a while (the worker may have been
    // preempted on this very core).
    for (int spin = 0; done_.load(std::memory_order_acquire) < blocks; ++spin) {
      relax();
      if (spin > kCallerSpins) std::this_thread::yield();
    }
    std::exception_ptr error;
    {
      const std::lock_guard<std::mutex> lock(errorLock_);
      error = std::exchange(error_, nullptr);
    }
    busy_.store(false, std::memory_order_release);
    if (error) std::rethrow_exception(error);
    return true;
  }

 private:
  // How long an idle worker watches for the next job before it sleeps (some hundred
  // microseconds: the gap between a step's evaluations, and between steps, is shorter), and how
  // long the caller spins on a block a worker runs before it yields its core.
  static constexpr int kSpins = 1 << 14;
  static constexpr int kCallerSpins = 1 << 10;
  // Past kSpinsBeforeYield an idle worker yields its core every kYieldEvery pauses: on a busy
  // machine the caller, whose next loop it waits for, may be queued behind it on this core. The
  // loops of one step follow each other sooner than that, so a quiet machine never yields.
  static constexpr int kSpinsBeforeYield = 1 << 10;
  static constexpr int kYieldEvery = 16;

  static unsigned generationOf(std::uint64_t job) { return unsigned(job >> 32); }

  // Runs blocks of job `generation` until none is left; returns how many it ran.
  int claim(unsigned generation) {
    int ran = 0;
    std::uint64_t job = job_.load(std::memory_order_acquire);
    for (;;) {
      const int next = int(job >> 16 & 0xffff), blocks = int(job & 0xffff);
      if (generationOf(job) != generation || next >= blocks) return ran;
      // A failed exchange reloads job: another thread took the block.
      if (!job_.compare_exchange_weak(job, job + (std::uint64_t(1) << 16),
                                      std::memory_order_acq_rel, std::memory_order_acquire))
        continue;
      runBlock(next);
      done_.fetch_add(1, std::memory_order_release);
      ++ran;
      job = job_.load(std::memory_order_acquire);
    }
  }

  // Runs one block. An exception (std::bad_alloc) is kept, the first of the job, for its caller
  // to rethrow once every block is done: none escapes a worker, whose end would terminate.
  void runBlock(int block) {
    try {
      function_(context_, block * grain_, std::min(count_, (block + 1) * grain_));
    } catch (...) {
      const std::lock_guard<std::mutex> lock(errorLock_);
      if (!error_) error_ = std::current_exception();
    }
  }

  void work(int id) {
    unsigned seen = generationOf(job_.load(std::memory_order_acquire));
    for (;;) {
      std::uint64_t job = job_.load(std::memory_order_acquire);
      for (int spin = 0; generationOf(job) == seen && spin < kSpins; ++spin) {
        relax();
        if (spin >= kSpinsBeforeYield && spin % kYieldEvery == 0) std::this_thread::yield();
        job = job_.load(std::memory_order_acquire);
      }
      if (generationOf(job) == seen) {
        std::unique_lock<std::mutex> lock(sleepLock_);
        sleeping_.fetch_add(1, std::memory_order_seq_cst);
        wake_.wait(lock,
                   [&] { return generationOf(job_.load(std::memory_order_seq_cst)) != seen; });
        sleeping_.fetch_sub(1, std::memory_order_relaxed);
        job = job_.load(std::memory_order_acquire);
      }
      seen = generationOf(job);
      // Workers beyond the job's thread count sit it out (setThreadCount lowered the count).
      if (id < participants_.load(std::memory_order_relaxed))
        gWorkerBlocks.fetch_add(claim(seen), std::memory_order_relaxed);
    }
  }

  std::mutex startLock_;
  std::vector<std::thread> threads_;

  std::atomic<bool> busy_{false};
  std::atomic<std::uint64_t> job_{0};
  unsigned generation_ = 0;  // written by the caller that holds busy_
  detail::BlockFunction function_ = nullptr;
  void* context_ = nullptr;
  int count_ = 0, grain_ = 1;
  std::atomic<int> participants_{0};
  std::atomic<int> done_{0};

  std::mutex errorLock_;
  std::exception_ptr error_;  // the job's first exception

  std::mutex sleepLock_;
  std::condition_variable wake_;
  std::atomic<int> sleeping_{0};
};

}  // namespace

int threadCount() { return limit().load(std::memory_order_relaxed); }

void setThreadCount(int n) { limit().store(clampThreads(n), std::memory_order_relaxed); }

void startWorkers() {
  const int threads = threadCount();
  if (threads > 1) Workers::get().start(threads);
}

std::uint64_t splitLoops() { return gSplitLoops.load(std::memory_order_relaxed); }

std::uint64_t workerBlocks() { return gWorkerBlocks.load(std::memory_order_relaxed); }

int grainFor(int count, int least) {
  const long perThread = (long(count) + threadCount() - 1) / threadCount();
  return static_cast<int>(std::max<long>({perThread, least, 1}));
}

namespace detail {
void runBlocks(int count, int grain, BlockFunction function, void* context) {
  const int threads = threadCount();
  const long blocks = grain > 0 ? (long(count) + grain - 1) / grain : 1;
  if (threads > 1 && blocks > 1 && blocks <= 0xffff) {
    Workers& workers = Workers::get();
    workers.start(threads);  // nothing to do once finalize has started them
    if (workers.run(count, grain, function, context, static_cast<int>(blocks), threads)) {
      gSplitLoops.fetch_add(1, std::memory_order_relaxed);
      return;
    }
  }
  if (count > 0) function(context, 0, count);
}
}  // namespace detail

}  // namespace a3
