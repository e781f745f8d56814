#pragma once
// A time stepper advances any ParticleSystem by h using only evalF, unless it asks for more.

#include <cstdint>
#include <string>
#include <string_view>

#include "a3/particle_system.h"
#include "a3/preconditioner.h"

namespace a3 {

/// What the last step did, beyond moving the state (for the HUD, the CLI and benchmarks).
struct StepStats {
  int substeps = 1;          ///< accepted sub-steps inside this step (adaptive steppers)
  int rejections = 0;        ///< rejected trial sub-steps (adaptive steppers)
  int linearIterations = 0;  ///< iterations of the linear solver (implicit steppers)
  bool converged = true;     ///< false when an inner solve or controller gave up
  /// The step could not be computed (a norm, residual or update overflowed or is not
  /// finite): the state it leaves is not finite, and Simulation reports a divergence.
  bool diverged = false;
  /// Why, when !converged or diverged, recorded without allocating (a step that fails must
  /// not allocate either): a printf format of static storage duration and the numbers it
  /// prints, in order, all doubles (%.0f for a count). message() writes the text.
  const char* why = nullptr;
  double whyValues[3] = {};

  /// Records why the step failed, with up to three numbers for the format.
  void explain(const char* format, double a = 0.0, double b = 0.0, double c = 0.0) {
    why = format;
    whyValues[0] = a;
    whyValues[1] = b;
    whyValues[2] = c;
  }
  /// The text of why with its numbers; empty when the step went well.
  std::string message() const;
};

/// Settings that some steppers take and the others ignore: the front ends give them through
/// TimeStepper::configure, whatever the stepper is.
struct StepperOptions {
  double tolerance = 1e-6;  ///< the adaptive stepper's relative and absolute error per step
  Preconditioner preconditioner = Preconditioner::kBlockJacobi;  ///< implicit Euler's CG
  int substeps = 0;    ///< the position-based stepper's substeps a step (0: its default)
  int iterations = 1;  ///< its sweeps over the rows a substep
};

class TimeStepper {
 public:
  virtual ~TimeStepper() = default;
  /// Takes the options that concern this stepper (the default takes none).
  virtual void configure(const StepperOptions& /*options*/) {}
  /// The preconditioner of the linear solves its steps make, for reports ("block-jacobi");
  /// empty when it makes none.
  virtual std::string_view preconditionerName() const { return {}; }

  /// Advances system by h; the stored state changes only at the end, in one setState.
  virtual void takeStep(ParticleSystem& system, double h) = 0;
  /// Order of accuracy of the global error.
  virtual int order() const = 0;
  virtual std::string_view name() const = 0;

  const StepStats& lastStep() const { return stats_; }
  /// evalF calls made since construction.
  std::uint64_t evaluations() const { return evaluations_; }

 protected:
  /// Every evalF a stepper makes goes through here, so that calls are counted.
  void eval(const ParticleSystem& system, const State& X, double t, State& dXdt) {
    ++evaluations_;
    system.evalF(X, t, dXdt);
  }
  /// Sizes a scratch vector to n entries; allocates only when n changes.
  static void fit(State& v, Eigen::Index n) {
    if (v.size() != n) v.resize(n);
  }

  StepStats stats_;

 private:
  std::uint64_t evaluations_ = 0;
};

}  // namespace a3
