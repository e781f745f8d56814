#include "steppers/forward_euler.h"

namespace a3 {

void ForwardEuler::takeStep(ParticleSystem& system, double h) {
  const State& X = system.state();
  const double t = system.time();
  fit(f_, X.size());
  fit(next_, X.size());
  eval(system, X, t, f_);
  // X_{n+1} = X_n + h f(X_n, t_n)
  next_ = X + h * f_;
  system.exchangeState(next_, t + h);
}

}  // namespace a3
