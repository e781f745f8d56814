#include "a3/rk4.h"

namespace a3 {

void RK4::takeStep(ParticleSystem& system, double h) {
  const State& X = system.state();
  const double t = system.time();
  const Eigen::Index n = X.size();
  for (State* v : {&k1_, &k2_, &k3_, &k4_, &stage_}) fit(*v, n);
  // k1 = f(X, t)
  eval(system, X, t, k1_);
  // k2 = f(X + h/2 k1, t + h/2)
  stage_ = X + (0.5 * h) * k1_;
  eval(system, stage_, t + 0.5 * h, k2_);
  // k3 = f(X + h/2 k2, t + h/2)
  stage_ = X + (0.5 * h) * k2_;
  eval(system, stage_, t + 0.5 * h, k3_);
  // k4 = f(X + h k3, t + h)
  stage_ = X + h * k3_;
  eval(system, stage_, t + h, k4_);
  // X_{n+1} = X + h/6 (k1 + 2 k2 + 2 k3 + k4)
  stage_ = X + (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  system.setState(stage_, t + h);
}

}  // namespace a3
