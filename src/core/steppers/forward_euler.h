#pragma once

#include "a3/time_stepper.h"

namespace a3 {

/// X_{n+1} = X_n + h f(X_n, t_n)
class ForwardEuler final : public TimeStepper {
 public:
  void takeStep(ParticleSystem& system, double h) override;
  int order() const override { return 1; }
  std::string_view name() const override { return "Euler"; }

 private:
  State f_, next_;
};

}  // namespace a3
