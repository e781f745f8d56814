#pragma once

#include "a3/time_stepper.h"

namespace a3 {

/// The classic fourth-order Runge–Kutta method:
///   k1 = f(X, t), k2 = f(X + h/2 k1, t + h/2), k3 = f(X + h/2 k2, t + h/2),
///   k4 = f(X + h k3, t + h), X_{n+1} = X + h/6 (k1 + 2 k2 + 2 k3 + k4).
class RK4 final : public TimeStepper {
 public:
  void takeStep(ParticleSystem& system, double h) override;
  int order() const override { return 4; }
  std::string_view name() const override { return "RK4"; }

 private:
  State k_, sum_, stage_;  // the current slope, the running sum of slopes, the stage
};

}  // namespace a3
