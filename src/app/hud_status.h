#pragma once
// The HUD's status lines for a simulation: the same words in the window and in headless frames.

#include <string>
#include <vector>

#include "a3/simulation.h"

namespace a3::app {

/// How the last frames went, when a clock runs (the window); headless frames have none.
struct FrameTiming {
  int stepsPerFrame = 0;
  double msPerStep = 0.0;
  double fps = 0.0;
  bool behind = false;  ///< the solver cannot keep up with real time
};

/// system, solver, h, t, energy, then timing and the stepper's statistics when non-trivial.
std::vector<std::string> hudStatus(const Simulation& sim, char solver, const FrameTiming* timing,
                                   bool paused);

/// The divergence message, or the last warning, or empty.
std::string hudAlert(const Simulation& sim);

}  // namespace a3::app
