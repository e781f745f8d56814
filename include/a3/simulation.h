#pragma once
// A system, a stepper and a step size: the loop both front ends and the tests run.

#include <memory>
#include <optional>
#include <string>

#include "a3/particle_system.h"
#include "a3/time_stepper.h"

namespace a3 {

class EnergyCheck;

/// Told as a step enters each of its stages, so that a front end can time them: the library
/// itself reads no clock. enter(kDone) ends every step, diverged or not.
class StepStages {
 public:
  enum Stage { kStepper, kProjections, kChecks, kDone };
  virtual ~StepStages() = default;
  virtual void enter(Stage stage) = 0;
};

class Simulation {
 public:
  Simulation(std::unique_ptr<ParticleSystem> system, std::unique_ptr<TimeStepper> stepper,
             double h);
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  ~Simulation();

  /// One step: the stepper's step, then the system's projection, then the divergence checks:
  /// the system's own (a non-finite or huge state, a torn spring) and, for a mechanical
  /// system, its energy balance (system/energy_check.h).
  /// Returns false (and keeps the last sane state) if the step diverged; see divergence().
  bool step();
  /// Up to n steps; stops early on divergence. Returns the number of steps taken.
  long advance(long n);

  /// Back to the initial state, step 0, no divergence.
  void reset();
  /// Starts the energy balance again from the current state: after the user has fed the
  /// system energy no scene source accounts for (a dragged particle, a moved sphere).
  void restartEnergyCheck();
  /// How close the run came to the energy check's bound: the largest (E - E(0) - W) / S, in
  /// the check's terms (system/energy_check.h; it stops a run beyond 10), 0 for a system that
  /// is not mechanical.
  double largestEnergyExcess() const;

  ParticleSystem& system() { return *system_; }
  const ParticleSystem& system() const { return *system_; }
  TimeStepper& stepper() { return *stepper_; }
  const TimeStepper& stepper() const { return *stepper_; }
  /// Another stepper or step size from the current state on (the window's solver keys).
  void setStepper(std::unique_ptr<TimeStepper> stepper) { stepper_ = std::move(stepper); }
  void setStepSize(double h) { h_ = h; }
  /// Who is told of each step's stages (the window's timings), or nullptr; not owned.
  void setStageListener(StepStages* listener) { stages_ = listener; }
  double stepSize() const { return h_; }
  long steps() const { return steps_; }

  /// The message of the last divergence: step, time, cause and what to try.
  const std::optional<std::string>& divergence() const { return divergence_; }
  /// Set when an inner solve did not converge on the last step (the step was still taken):
  /// "step N: " and the stepper's message, written when asked (a step does not allocate).
  std::optional<std::string> warning() const;
  /// Whether there is a warning, without writing it.
  bool hasWarning() const { return warningStep_ != 0; }

 private:
  std::unique_ptr<ParticleSystem> system_;
  std::unique_ptr<TimeStepper> stepper_;
  double h_;
  long steps_ = 0;
  State saved_;
  std::optional<std::string> divergence_;
  long warningStep_ = 0;  ///< the step warningStats_ are of, 0 for none
  StepStats warningStats_;
  std::unique_ptr<EnergyCheck> energy_;  ///< for a mechanical system
  StepStages* stages_ = nullptr;
};

}  // namespace a3
