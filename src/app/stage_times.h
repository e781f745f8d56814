#pragma once
// Wall time of each stage of the window's frames (the stepper, the projections, the checks,
// drawing the scene and the panel), averaged over the last frames. The clock is read here, in
// the front end: Simulation only says which stage a step enters (a3/simulation.h).

#include <array>
#include <chrono>
#include <cstddef>

#include "a3/simulation.h"

namespace a3::app {

class StageTimes final : public StepStages {
 public:
  using Clock = std::chrono::steady_clock;
  enum Row { kStepper, kProjections, kChecks, kScene, kPanel, kRows };
  static constexpr std::size_t kFrames = 30;  ///< the averages' window

  /// "forces + solve", "projections + collisions", ...: what each row measures.
  static const char* name(Row row);

  /// Simulation's stages: the time since the last one goes to the stage it ended.
  void enter(Stage stage) override;
  /// Time the front end measured itself (drawing) for this frame.
  void add(Row row, double seconds) { current_[row] += seconds; }
  /// Ends a frame: its sums join the last kFrames frames'.
  void endFrame();
  /// Milliseconds a frame spent on `row`, averaged over the last frames (0 before any).
  double meanMs(Row row) const;
  std::size_t frames() const { return count_; }

 private:
  using Sums = std::array<double, kRows>;
  Sums current_{};
  std::array<Sums, kFrames> past_{};
  std::size_t next_ = 0, count_ = 0;
  int stage_ = -1;  ///< the step's stage now running, or -1 between steps
  Clock::time_point since_;
};

}  // namespace a3::app
