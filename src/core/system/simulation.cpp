#include "a3/simulation.h"

#include <cstdio>

#include "system/divergence.h"

namespace a3 {

Simulation::Simulation(std::unique_ptr<ParticleSystem> system, std::unique_ptr<TimeStepper> stepper,
                       double h)
    : system_(std::move(system)), stepper_(std::move(stepper)), h_(h) {}

bool Simulation::step() {
  if (divergence_) return false;
  saved_ = system_->state();
  const double t0 = system_->time();
  stepper_->takeStep(*system_, h_);
  system_->projectStep(saved_, h_);

  const StepStats& stats = stepper_->lastStep();
  if (!stats.converged) {
    warningStep_ = steps_ + 1;
    warningStats_ = stats;
  } else {
    warningStep_ = 0;
  }

  // The stepper's own finding names the cause; otherwise the state is checked.
  if (auto why = stats.diverged ? std::optional<std::string>(stats.message())
                                : system_->findDivergence(system_->state())) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "diverged at step %ld (t = %.6g s): %s; try a smaller step than h = %g or a "
                  "more stable solver",
                  steps_ + 1, t0 + h_, why->c_str(), h_);
    divergence_ = buf;
    system_->setState(saved_, t0);
    return false;
  }
  ++steps_;
  return true;
}

long Simulation::advance(long n) {
  long k = 0;
  while (k < n && step()) ++k;
  return k;
}

std::optional<std::string> Simulation::warning() const {
  if (warningStep_ == 0) return std::nullopt;
  return "step " + std::to_string(warningStep_) + ": " + warningStats_.message();
}

void Simulation::reset() {
  system_->reset();
  steps_ = 0;
  divergence_.reset();
  warningStep_ = 0;
}

}  // namespace a3
