#pragma once
// The HUD's status lines for a simulation: the same words in the window and in headless frames.

#include <string>
#include <vector>

#include "a3/simulation.h"

namespace a3::app {

/// How the recent frames went, when a clock runs (the window); headless frames have none.
struct FrameTiming {
  double stepsPerFrame = 0.0;  ///< mean over the recent frames
  double msPerStep = 0.0;      ///< mean over their steps
  double fps = 0.0;            ///< frames / elapsed time over them; 0: not known yet
  bool behind = false;         ///< the solver cannot keep up with real time
};

/// system, solver, h, t, energy (the radius drift |x| - r0 for the simple system), then the
/// timing while running, the statistics of implicit Euler and RK45, the swing and the wind.
std::vector<std::string> hudStatus(const Simulation& sim, char solver, const FrameTiming* timing,
                                   bool paused);

/// The divergence message (in the window with how to reset), or the last warning, or empty.
std::string hudAlert(const Simulation& sim, bool window);

}  // namespace a3::app
