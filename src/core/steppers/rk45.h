#pragma once

#include "a3/time_stepper.h"
#include "steppers/tolerance_control.h"

namespace a3 {

/// Dormand–Prince 5(4) with error control (Hairer, Nørsett & Wanner, "Solving ODEs I", II.4–5).
/// takeStep(h) covers exactly h with as many accepted sub-steps as the tolerance needs. Each
/// sub-step propagates the fifth-order solution; the embedded fourth-order one estimates the
/// error, measured as in common ODE libraries:
///   err = sqrt(mean_i (e_i / (atol + rtol max(|X_i|, |X'_i|)))²),  accepted when err <= 1,
/// and the next sub-step is h' = h min(5, max(0.2, 0.9 err^(-1/5))) (no growth right after a
/// rejection). The last stage is the first of the next sub-step (FSAL), also across takeStep
/// calls while the stored state is untouched. The sub-step size is remembered between calls.
class RK45 final : public TimeStepper, public ToleranceControl {
 public:
  void takeStep(ParticleSystem& system, double h) override;
  int order() const override { return 5; }
  std::string_view name() const override { return "RK45"; }

  /// Relative and absolute tolerances of the error estimate (both 1e-6 by default).
  void setTolerance(double rtol, double atol) {
    rtol_ = rtol;
    atol_ = atol;
  }
  void setTolerance(double tol) override { setTolerance(tol, tol); }
  void configure(const StepperOptions& options) override { setTolerance(options.tolerance); }
  double relativeTolerance() const { return rtol_; }
  double absoluteTolerance() const { return atol_; }

 private:
  // takeStep's stages: beginStep; per sub-step, stages and error (or finishUnchecked); endStep.
  void beginStep(ParticleSystem& system);
  void stages(ParticleSystem& system, double t, double step);
  double error(double step) const;
  void finishUnchecked(double step, double remaining);
  void endStep(ParticleSystem& system, double tEnd, double hs);

  double rtol_ = 1e-6, atol_ = 1e-6;
  double hNext_ = 0.0;      // sub-step size for the next sub-step (0: none yet)
  bool fsalValid_ = false;  // k1_ = f(fsalState_, fsalTime_)
  const ParticleSystem* fsalSystem_ = nullptr;
  double fsalTime_ = 0.0;
  State fsalState_;
  State y_, k1_, k2_, k3_, k4_, k5_, k6_, k7_, stage_, trial_;
};

}  // namespace a3
