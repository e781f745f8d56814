#include "a3/rk4.h"

namespace a3 {

void RK4::takeStep(ParticleSystem& system, double h) {
  const State& X = system.state();
  const double t = system.time();
  const Eigen::Index n = X.size();
  for (State* v : {&k_, &sum_, &stage_}) fit(*v, n);
  const double* x = X.data();
  double* k = k_.data();
  double* sum = sum_.data();
  double* stage = stage_.data();
  // Three vectors instead of five: the slopes are summed as they come (in the order of
  // k1 + 2 k2 + 2 k3 + k4, so the bits are those of the formula), each in the loop that also
  // forms the next stage.
  // k1 = f(X, t);  sum = k1,  stage = X + h/2 k1
  eval(system, X, t, k_);
  for (Eigen::Index i = 0; i < n; ++i) {
    sum[i] = k[i];
    stage[i] = x[i] + (0.5 * h) * k[i];
  }
  // k2 = f(X + h/2 k1, t + h/2);  sum += 2 k2,  stage = X + h/2 k2
  eval(system, stage_, t + 0.5 * h, k_);
  for (Eigen::Index i = 0; i < n; ++i) {
    sum[i] += 2.0 * k[i];
    stage[i] = x[i] + (0.5 * h) * k[i];
  }
  // k3 = f(X + h/2 k2, t + h/2);  sum += 2 k3,  stage = X + h k3
  eval(system, stage_, t + 0.5 * h, k_);
  for (Eigen::Index i = 0; i < n; ++i) {
    sum[i] += 2.0 * k[i];
    stage[i] = x[i] + h * k[i];
  }
  // k4 = f(X + h k3, t + h);  X_{n+1} = X + h/6 (k1 + 2 k2 + 2 k3 + k4)
  eval(system, stage_, t + h, k_);
  for (Eigen::Index i = 0; i < n; ++i) stage[i] = x[i] + (h / 6.0) * (sum[i] + k[i]);
  system.exchangeState(stage_, t + h);
}

}  // namespace a3
