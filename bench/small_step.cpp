// The step a3-targets times for the 15 × 15 cloth's RK4 rate (its "small" target), a given
// number of times and nothing else, for a profiler: run it for two step counts under
// `valgrind --tool=callgrind` and the difference of the instruction counts over the
// difference of the counts is the cost of one step.
//
//   a3-small-step [steps]      (default 10000)

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "a3/parallel.h"
#include "a3/stepper_registry.h"
#include "unit_cloth.h"

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 10000;
  if (steps < 0) {
    std::fprintf(stderr, "usage: a3-small-step [steps >= 0]\n");
    return 2;
  }
  a3::setThreadCount(1);
  auto cloth = a3::bench::unitCloth(15);
  auto stepper = a3::findStepper('r')->make();
  // As a3-targets' Stepping: RK4 at h = 1e-3, the pins put back after each step, and back to
  // the start every 200 steps.
  for (long k = 1; k <= steps; ++k) {
    stepper->takeStep(*cloth, 1e-3);
    cloth->projectState();
    if (k % 200 == 0) cloth->reset();
  }
  std::printf("%ld steps, sum of the state %.17g\n", steps, cloth->state().sum());
  return 0;
}
