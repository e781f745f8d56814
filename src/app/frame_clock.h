#pragma once
// The window's frame rate and step cost over the recent frames, not one frame's.

#include <chrono>
#include <deque>

#include "hud_status.h"

namespace a3::app {

class FrameClock {
 public:
  using Clock = std::chrono::steady_clock;
  /// Averages over the frames of the last `seconds` of wall time.
  explicit FrameClock(double seconds = 1.0) : seconds_(seconds) {}

  /// A frame ended at `now`, after `steps` steps that took `stepSeconds`.
  void frame(Clock::time_point now, long steps, double stepSeconds);
  /// Forgets the past (paused: the next frames start a new window).
  void clear() { frames_.clear(); }
  /// fps = (frames - 1) / (newest - oldest) over the window, 0 until two frames are known;
  /// steps per frame and ms per step are means over it.
  FrameTiming timing() const;

 private:
  struct Frame {
    Clock::time_point end;
    long steps;
    double stepSeconds;
  };
  double seconds_;
  std::deque<Frame> frames_;
};

}  // namespace a3::app
