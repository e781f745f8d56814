#include "steppers/trapezoidal.h"

namespace a3 {

void Trapezoidal::takeStep(ParticleSystem& system, double h) {
  const State& X = system.state();
  const double t = system.time();
  fit(f0_, X.size());
  fit(f1_, X.size());
  fit(predictor_, X.size());
  // f0 = f(X, t)
  eval(system, X, t, f0_);
  // f1 = f(X + h f0, t + h)
  predictor_ = X + h * f0_;
  eval(system, predictor_, t + h, f1_);
  // X_{n+1} = X + h/2 (f0 + f1); the predictor's storage holds the result.
  predictor_ = X + (0.5 * h) * (f0_ + f1_);
  system.exchangeState(predictor_, t + h);
}

}  // namespace a3
