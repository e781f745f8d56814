#include "a3/thread_rates.h"

#include <algorithm>

namespace a3 {

namespace {
constexpr auto kRelaxed = std::memory_order_relaxed;
}  // namespace

void ThreadRates::cut(int n, int threads, int* cut) {
  if (threads_.load(kRelaxed) != threads) {
    for (int k = 0; k < threads; ++k) rate_[k].store(0.0, kRelaxed);
    threads_.store(threads, kRelaxed);
  }
  // One reading of the rates: the cuts below are in order whatever other evaluations write.
  std::array<double, kMaxThreads> rate;
  double total = 0.0;
  bool measured = true;
  for (int k = 0; k < threads; ++k) {
    rate[k] = rate_[k].load(kRelaxed);
    total += rate[k];
    measured = measured && rate[k] > 0.0;
  }
  // cut_k = n R_k / R, R_k = Σ_{j<k} r_j, R = R_threads
  double before = 0.0;
  for (int k = 0; k < threads; ++k) {
    cut[k] =
        measured ? std::min(n, static_cast<int>(n * (before / total))) : shareBegin(n, k, threads);
    before += rate[k];
  }
  cut[threads] = n;
}

void ThreadRates::record(int k, int threads, int particles, double seconds) {
  if (!(seconds > 0.0) || threads_.load(kRelaxed) != threads) return;
  // r_k ← particles per second of this evaluation, smoothed over about 8 of them.
  const double r = particles / seconds;
  const double old = rate_[k].load(kRelaxed);
  rate_[k].store(old > 0.0 ? old + (r - old) / 8 : r, kRelaxed);
}

}  // namespace a3
