#include "steppers/rk4.h"

#include "parallel/kernel_clones.h"

namespace a3 {

namespace {
// The state arithmetic between the evaluations, element by element (so every kernel clone
// gives the bits of the formula). With c the stage's fraction of h:

// sum = k1,  stage = X + c k1
A3_KERNEL_BODY void firstStageBody(const double* __restrict x, const double* __restrict k, double c,
                                   double* __restrict sum, double* __restrict stage, long n) {
  for (long i = 0; i < n; ++i) {
    sum[i] = k[i];
    stage[i] = x[i] + c * k[i];
  }
}
A3_KERNEL_CLONES(firstStage, firstStageBody)

// sum += 2 k,  stage = X + c k
A3_KERNEL_BODY void middleStageBody(const double* __restrict x, const double* __restrict k,
                                    double c, double* __restrict sum, double* __restrict stage,
                                    long n) {
  for (long i = 0; i < n; ++i) {
    sum[i] += 2.0 * k[i];
    stage[i] = x[i] + c * k[i];
  }
}
A3_KERNEL_CLONES(middleStage, middleStageBody)

// X_{n+1} = X + c (sum + k4), with c = h/6
A3_KERNEL_BODY void lastStageBody(const double* __restrict x, const double* __restrict k,
                                  const double* __restrict sum, double c, double* __restrict out,
                                  long n) {
  for (long i = 0; i < n; ++i) out[i] = x[i] + c * (sum[i] + k[i]);
}
A3_KERNEL_CLONES(lastStage, lastStageBody)
}  // namespace

void RK4::takeStep(ParticleSystem& system, double h) {
  const State& X = system.state();
  const double t = system.time();
  const Eigen::Index n = X.size();
  for (State* v : {&k_, &sum_, &stage_}) fit(*v, n);
  const double* x = X.data();
  const double* k = k_.data();
  double* sum = sum_.data();
  double* stage = stage_.data();
  // Three vectors instead of five: the slopes are summed as they come (in the order of
  // k1 + 2 k2 + 2 k3 + k4, so the bits are those of the formula), each in the loop that also
  // forms the next stage.
  // k1 = f(X, t);  sum = k1,  stage = X + h/2 k1
  eval(system, X, t, k_);
  firstStage(x, k, 0.5 * h, sum, stage, long(n));
  // k2 = f(X + h/2 k1, t + h/2);  sum += 2 k2,  stage = X + h/2 k2
  eval(system, stage_, t + 0.5 * h, k_);
  middleStage(x, k, 0.5 * h, sum, stage, long(n));
  // k3 = f(X + h/2 k2, t + h/2);  sum += 2 k3,  stage = X + h k3
  eval(system, stage_, t + 0.5 * h, k_);
  middleStage(x, k, h, sum, stage, long(n));
  // k4 = f(X + h k3, t + h);  X_{n+1} = X + h/6 (k1 + 2 k2 + 2 k3 + k4)
  eval(system, stage_, t + h, k_);
  lastStage(x, k, sum, h / 6.0, stage, long(n));
  system.exchangeState(stage_, t + h);
}

}  // namespace a3
