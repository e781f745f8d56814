#include "frame_clock.h"

namespace a3::app {

void FrameClock::frame(Clock::time_point now, long steps, double stepSeconds) {
  frames_.push_back({now, steps, stepSeconds});
  const auto window =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds_));
  while (frames_.size() > 2 && now - frames_.front().end > window) frames_.pop_front();
}

FrameTiming FrameClock::timing() const {
  FrameTiming t;
  if (frames_.size() < 2) return t;
  const double span =
      std::chrono::duration<double>(frames_.back().end - frames_.front().end).count();
  if (span <= 0) return t;
  t.fps = double(frames_.size() - 1) / span;
  long steps = 0;
  double spent = 0;
  // The oldest frame only opens the window: its steps belong to the time before it.
  for (std::size_t k = 1; k < frames_.size(); ++k)
    steps += frames_[k].steps, spent += frames_[k].stepSeconds;
  t.stepsPerFrame = double(steps) / double(frames_.size() - 1);
  t.msPerStep = steps > 0 ? 1000.0 * spent / double(steps) : 0.0;
  return t;
}

}  // namespace a3::app
