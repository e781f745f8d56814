#pragma once

#include "a3/time_stepper.h"

namespace a3 {

/// The explicit trapezoidal rule (Heun): f0 = f(X, t), f1 = f(X + h f0, t + h),
/// X_{n+1} = X + h/2 (f0 + f1).
class Trapezoidal final : public TimeStepper {
 public:
  void takeStep(ParticleSystem& system, double h) override;
  int order() const override { return 2; }
  std::string_view name() const override { return "Trapezoidal"; }

 private:
  State f0_, f1_, predictor_;
};

}  // namespace a3
