#include "parallel/thread_rates.h"

#include <algorithm>

#include "parallel/core_load.h"

namespace a3 {

namespace {
constexpr auto kRelaxed = std::memory_order_relaxed;
// While splitting, one serial evaluation in kSerialProbe; while not, a burst of kBurst split
// ones after kMinSplitProbe evaluations, then twice as many each time they lose, up to
// kMaxSplitProbe. A burst as long as a window: on a busy machine one split evaluation in a few
// waits for a core, and a short burst would judge by that one. kSerialProbe is odd, so that
// the probes of a stepper that evaluates 2 or 4 times a step visit every stage in turn (with
// cycle timing each stage leaves the caller different work; 64 probed the same stage always),
// and the serial time measured while splitting is smoothed over kProbeSmoothing probes.
constexpr long kSerialProbe = 63;
constexpr double kProbeSmoothing = 4;
constexpr long kMinSplitProbe = 16;
constexpr long kMaxSplitProbe = 1024;
constexpr int kBurst = 16;
// Splitting is judged on the mean of this many split evaluations: a busy machine makes some
// of them wait a scheduler slice for a core, and only the mean says whether splitting pays.
// A window or a burst whose sum already exceeds what its mean may be to win ends at once:
// whatever its remaining samples, it has lost (on a busy machine, after a few evaluations
// instead of all of them, which in a short run are a large share of it).
constexpr int kWindow = 16;
// The first four evaluations: serial and split, each kind once cold (the plan built, the
// helpers' scratch sized: not timed) and once timed.
constexpr long kWarmUp = 4;
// A split must take at most this share of the serial time to be taken up again: a split
// that only just wins is not worth the risk of a busy machine.
constexpr double kSplitGain = 0.9;

// The largest mean split time that wins: T_serial while splitting, kSplitGain T_serial to split
// again. The window's early end and its decision both judge by it.
double allowedMean(bool splitting, double serial) {
  return (splitting ? 1.0 : kSplitGain) * serial;
}
}  // namespace

ThreadRates::Choice ThreadRates::choose(int threads) {
  // Other programs take the cores: serial, untimed, and the schedule below waits.
  if (!coresFreeFor(threads)) return {};
  if (choiceThreads_.load(kRelaxed) != threads) {
    serialSeconds_.store(0.0, kRelaxed);
    splitSeconds_.store(0.0, kRelaxed);
    windowSeconds_.store(0.0, kRelaxed);
    windowCount_.store(0, kRelaxed);
    splitting_.store(true, kRelaxed);
    probeInterval_.store(kMinSplitProbe, kRelaxed);
    nextProbe_.store(kWarmUp + kSerialProbe, kRelaxed);
    evaluations_.store(0, kRelaxed);
    choiceThreads_.store(threads, kRelaxed);
  }
  const long e = evaluations_.fetch_add(1, kRelaxed);
  // The first split is cold: every helper takes a range (and sizes its scratch).
  if (alwaysSplit()) return {true, false, false, e == 0};
  // 0 serial, 1 split (cold), 2 serial, 3 split (timed)
  if (e < kWarmUp) return {e % 2 == 1, e >= 2, true, e == 1};
  const bool splitting = splitting_.load(kRelaxed);
  const long next = nextProbe_.load(kRelaxed);
  if (splitting && e >= next) {
    nextProbe_.store(e + kSerialProbe, kRelaxed);
    return {false, true, true, false};
  }
  if (!splitting && e >= next) return {true, true, true, false};  // a burst: ends in record
  return {splitting, true, false, false};
}

void ThreadRates::record(Choice c, double seconds) {
  if (!c.measure || !(seconds > 0.0)) return;
  // The evaluation just recorded (exactly, when one thread evaluates at a time).
  const long now = evaluations_.load(kRelaxed) - 1;
  const bool splitting = splitting_.load(kRelaxed);
  if (!c.split) {
    // T_serial ← a sample, smoothed over about 8 (over kProbeSmoothing probes while splitting).
    const double old = serialSeconds_.load(kRelaxed);
    const double weight = c.probe && now >= kWarmUp ? 1.0 / kProbeSmoothing : 1.0 / 8;
    serialSeconds_.store(old > 0.0 ? old + (seconds - old) * weight : seconds, kRelaxed);
    return;
  }
  if (now < kWarmUp) {
    splitSeconds_.store(seconds, kRelaxed);
  } else {
    // Split evaluations are judged by the window (or the burst): the mean of its times. It
    // wins with a mean of at most `allowed`; a sum beyond full × allowed has lost already.
    const int count = windowCount_.load(kRelaxed) + 1;
    const double sum = windowSeconds_.load(kRelaxed) + seconds;
    const int full = splitting ? kWindow : kBurst;
    const double allowed = allowedMean(splitting, serialSeconds_.load(kRelaxed));
    const bool lost = allowed > 0.0 && sum > full * allowed;
    if (count < full && !lost) {
      windowCount_.store(count, kRelaxed);
      windowSeconds_.store(sum, kRelaxed);
      return;
    }
    windowCount_.store(0, kRelaxed);
    windowSeconds_.store(0.0, kRelaxed);
    splitSeconds_.store(sum / count, kRelaxed);
  }
  const double split = splitSeconds_.load(kRelaxed), serial = serialSeconds_.load(kRelaxed);
  if (!(serial > 0.0)) return;
  const long interval = probeInterval_.load(kRelaxed);
  if (!(split <= allowedMean(splitting, serial))) {
    // Splitting does not pay: stop (or stay stopped), and sample it later than last time.
    const long longer =
        splitting && now < kWarmUp ? kMinSplitProbe : std::min(2 * interval, kMaxSplitProbe);
    probeInterval_.store(longer, kRelaxed);
    nextProbe_.store(now + longer, kRelaxed);
    splitting_.store(false, kRelaxed);
  } else if (!splitting) {
    // The burst won: split again.
    probeInterval_.store(std::max(interval / 2, kMinSplitProbe), kRelaxed);
    nextProbe_.store(now + kSerialProbe, kRelaxed);
    splitting_.store(true, kRelaxed);
  }
}

void ThreadRates::startEvaluation(double now) {
  const int code = pendingChoice_.exchange(-1, kRelaxed);
  if (code < 0) return;
  const double own = pendingSeconds_.load(kRelaxed);
  const double cycle = now - pendingStart_.load(kRelaxed);
  const Choice c{(code & 1) != 0, true, (code & 2) != 0, false};
  record(c, cycle >= own && cycle <= kPause * own ? cycle : own);
}

void ThreadRates::endEvaluation(Choice c, double start, double seconds) {
  if (!c.measure) return;
  pendingStart_.store(start, kRelaxed);
  pendingSeconds_.store(seconds, kRelaxed);
  pendingChoice_.store((c.split ? 1 : 0) | (c.probe ? 2 : 0), kRelaxed);
}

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
