#pragma once

#include "a3/time_stepper.h"

namespace a3 {

/// Semi-implicit (symplectic) Euler for mechanical systems:
///   v_{n+1} = v_n + h a(x_n, v_n, t_n),  x_{n+1} = x_n + h v_{n+1}.
/// On a linear oscillator it conserves E_h = ½(v² + ω²x² - ω² h v x) exactly and is stable for
/// hω < 2. Works only on a MechanicalSystem (it needs the x/v split); takeStep throws
/// std::invalid_argument on any other system.
class SymplecticEuler final : public TimeStepper {
 public:
  void takeStep(ParticleSystem& system, double h) override;
  int order() const override { return 1; }
  std::string_view name() const override { return "SymplecticEuler"; }

 private:
  State f_, next_;
};

}  // namespace a3
