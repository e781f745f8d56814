#pragma once
// The knob of an adaptive stepper: accuracy set by a tolerance instead of the step size.

namespace a3 {

/// A TimeStepper that also implements this controls its own sub-steps inside takeStep(h) and
/// is asked for accuracy through a tolerance (benchmarks sweep it instead of h).
class ToleranceControl {
 public:
  virtual ~ToleranceControl() = default;
  /// Sets the relative and absolute error tolerances to tol.
  virtual void setTolerance(double tol) = 0;
};

}  // namespace a3
