#include "a3/simulation.h"

#include <cstdio>

#include "a3/mechanical_system.h"
#include "system/divergence.h"
#include "system/energy_check.h"

namespace a3 {

Simulation::Simulation(std::unique_ptr<ParticleSystem> system, std::unique_ptr<TimeStepper> stepper,
                       double h)
    : system_(std::move(system)), stepper_(std::move(stepper)), h_(h) {
  restartEnergyCheck();
}
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

double Simulation::largestEnergyExcess() const { return energy_ ? energy_->largestExcess() : 0.0; }

void Simulation::restartEnergyCheck() {
  const MechanicalSystem* mech = system_->mechanical();
  if (!mech) return;
  if (!energy_) energy_ = std::make_unique<EnergyCheck>();
  energy_->start(*mech);
}

bool Simulation::step() {
  if (divergence_) return false;
  const auto enter = [this](StepStages::Stage s) {
    if (stages_) stages_->enter(s);
  };
  enter(StepStages::kStepper);
  saved_ = system_->state();
  const double t0 = system_->time();
  stepper_->takeStep(*system_, h_);
  enter(StepStages::kProjections);
  system_->projectStep(saved_, h_);
  enter(StepStages::kChecks);

  const StepStats& stats = stepper_->lastStep();
  if (!stats.converged) {
    warningStep_ = steps_ + 1;
    warningStats_ = stats;
  } else {
    warningStep_ = 0;
  }

  // The stepper's own finding names the cause; otherwise the state, then the energy.
  std::optional<std::string> why = stats.diverged ? std::optional<std::string>(stats.message())
                                                  : system_->findDivergence(system_->state());
  if (!why && energy_) why = energy_->afterStep(*system_->mechanical());
  if (why) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "diverged at step %ld (t = %.6g s): %s; try a smaller step than h = %g or a "
                  "more stable solver",
                  steps_ + 1, t0 + h_, why->c_str(), h_);
    divergence_ = buf;
    system_->setState(saved_, t0);
    enter(StepStages::kDone);
    return false;
  }
  ++steps_;
  enter(StepStages::kDone);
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
  restartEnergyCheck();
}

}  // namespace a3
