#include "stage_times.h"

namespace a3::app {

const char* StageTimes::name(Row row) {
  switch (row) {
    case kStepper:
      return "forces + solve";
    case kProjections:
      return "projections + collisions";
    case kChecks:
      return "divergence checks";
    case kScene:
      return "drawing the scene";
    case kPanel:
      return "drawing the panel";
    case kRows:
      break;
  }
  return "";
}

void StageTimes::enter(Stage stage) {
  const Clock::time_point now = Clock::now();
  // The stages run in order kStepper, kProjections, kChecks, and kDone ends the step.
  if (stage_ >= 0) current_[stage_] += std::chrono::duration<double>(now - since_).count();
  stage_ = stage == kDone ? -1 : int(stage);
  since_ = now;
}

void StageTimes::endFrame() {
  past_[next_] = current_;
  next_ = (next_ + 1) % kFrames;
  if (count_ < kFrames) ++count_;
  current_ = Sums{};
}

double StageTimes::meanMs(Row row) const {
  if (count_ == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 0; k < count_; ++k) sum += past_[k][row];
  return 1e3 * sum / double(count_);
}

}  // namespace a3::app
