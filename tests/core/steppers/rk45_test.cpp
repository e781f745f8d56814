// The adaptive Dormand–Prince stepper: exact coverage of h, FSAL, error proportional to tol,
// and cheaper than RK4 at equal accuracy.

#include "steppers/rk45.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "steppers/rk4.h"
#include "systems/simple_system.h"

namespace a3 {
namespace {

struct Outcome {
  double error;
  std::uint64_t evaluations;
  long substeps, rejections;
};

// SimpleSystem from t = 0 to T in outer steps of h; error = |X(T) - exact(T)|.
template <class Stepper>
Outcome integrate(Stepper& stepper, double h, int outerSteps) {
  SimpleSystem sys;
  Outcome r{0, 0, 0, 0};
  for (int k = 0; k < outerSteps; ++k) {
    stepper.takeStep(sys, h);
    r.substeps += stepper.lastStep().substeps;
    r.rejections += stepper.lastStep().rejections;
  }
  r.error = (sys.state() - sys.exact(sys.time())).norm();
  r.evaluations = stepper.evaluations();
  return r;
}

TEST(RK45, TakeStepCoversExactlyHAndCountsItsSubsteps) {
  SimpleSystem sys;
  RK45 rk;
  rk.setTolerance(1e-10);
  double t = 0;
  for (double h : {0.7, 1e-3, 2.5, 0.1}) {
    rk.takeStep(sys, h);
    t += h;
    EXPECT_EQ(sys.time(), t);
    EXPECT_TRUE(rk.lastStep().converged);
    EXPECT_GE(rk.lastStep().substeps, 1);
  }
  // A long step at a tight tolerance needs many sub-steps.
  rk.takeStep(sys, 10.0);
  EXPECT_GT(rk.lastStep().substeps, 20);
}

TEST(RK45, FirstSameAsLastCostsSixEvaluationsPerTrial) {
  RK45 rk;
  rk.setTolerance(1e-8);
  const Outcome r = integrate(rk, 0.5, 20);
  // One f at the very start, then six new stages per trial sub-step (the seventh is reused).
  EXPECT_EQ(r.evaluations, 1 + 6u * static_cast<std::uint64_t>(r.substeps + r.rejections));
}

TEST(RK45, GlobalErrorFollowsTheTolerance) {
  // Error per unit step is held near tol, so the global error at T = 10 should move by about
  // a decade per decade of tol: the fitted slope of log(error) over log(tol) is near 1.
  std::vector<double> lt, le;
  for (double tol = 1e-4; tol >= 1e-11; tol /= 10) {
    RK45 rk;
    rk.setTolerance(tol);
    const Outcome r = integrate(rk, 1.0, 10);
    std::printf("tol %.0e: error %.3e, %lu evaluations, %ld sub-steps, %ld rejections\n", tol,
                r.error, static_cast<unsigned long>(r.evaluations), r.substeps, r.rejections);
    lt.push_back(std::log10(tol));
    le.push_back(std::log10(r.error));
  }
  const double n = static_cast<double>(lt.size());
  double st = 0, se = 0, stt = 0, ste = 0;
  for (std::size_t k = 0; k < lt.size(); ++k) {
    st += lt[k];
    se += le[k];
    stt += lt[k] * lt[k];
    ste += lt[k] * le[k];
  }
  const double slope = (n * ste - st * se) / (n * stt - st * st);
  EXPECT_GT(slope, 0.75);
  EXPECT_LT(slope, 1.25);
  // Each decade of tol gains between half a decade and a decade and a half of error.
  for (std::size_t k = 1; k < le.size(); ++k) {
    EXPECT_LT(le[k], le[k - 1] - 0.5) << "tol 1e" << lt[k];
    EXPECT_GT(le[k], le[k - 1] - 1.5) << "tol 1e" << lt[k];
  }
}

TEST(RK45, FewerEvaluationsThanRK4AtEqualError) {
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    RK45 rk;
    rk.setTolerance(tol);
    const Outcome adaptive = integrate(rk, 1.0, 10);
    // The cheapest RK4 run (N steps over T = 10, N growing by 5%) at least as accurate.
    Outcome fixed{};
    for (int N = 10;; N = static_cast<int>(std::ceil(N * 1.05))) {
      RK4 rk4;
      fixed = integrate(rk4, 10.0 / N, N);
      if (fixed.error <= adaptive.error) break;
    }
    std::printf("error %.3e: RK45 %lu evaluations, RK4 %lu\n", adaptive.error,
                static_cast<unsigned long>(adaptive.evaluations),
                static_cast<unsigned long>(fixed.evaluations));
    EXPECT_LT(adaptive.evaluations, fixed.evaluations) << "tol " << tol;
  }
}

}  // namespace
}  // namespace a3
