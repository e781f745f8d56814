#include "hud_status.h"

#include <cstdio>

#include "a3/mechanical_system.h"
#include "forces/wind.h"
#include "printf_text.h"
#include "simple_lesson.h"
#include "steppers/implicit_euler.h"

namespace a3::app {

std::vector<std::string> hudStatus(const Simulation& sim, char solver, const FrameTiming* timing,
                                   bool paused) {
  const ParticleSystem& sys = sim.system();
  std::vector<std::string> lines;
  lines.push_back("system " + std::string(sys.name()) + "   solver " + solver + " (" +
                  std::string(sim.stepper().name()) + ")   h " + printfText("%g", sim.stepSize()));
  // The simple system's lesson is its radius: the exact flow keeps |x| = r0, Euler's grows.
  const std::optional<double> drift = radiusDrift(sys);
  lines.push_back(printfText("t %.3f s   ", sys.time()) +
                  (drift ? printfText("|x| - r0 %+.3e", *drift)
                         : printfText("energy %.5g J", sys.energy(sys.state(), sys.time()))) +
                  "   step " + std::to_string(sim.steps()));
  // Timing from a window of recent frames, and only while the clock runs.
  if (timing && !paused && timing->fps > 0) {
    std::string line = printfText("%.0f fps", timing->fps);
    if (timing->stepsPerFrame > 0)
      line += printfText("   %.1f steps/frame   %.3f ms/step", timing->stepsPerFrame,
                         timing->msPerStep);
    if (timing->behind) line += "   (cannot keep up: slow motion)";
    lines.push_back(line);
  }
  // The stepper's statistics where they mean something: CG iterations for implicit Euler,
  // accepted and rejected sub-steps for the adaptive RK45.
  const StepStats& st = sim.stepper().lastStep();
  const std::string_view preconditioner = sim.stepper().preconditionerName();
  if (!preconditioner.empty() && sim.steps() > 0)
    lines.push_back("last step: " + std::to_string(st.linearIterations) + " CG iterations (" +
                    std::string(preconditioner) + ")");
  else if (solver == 'a' && sim.steps() > 0)
    lines.push_back("last step: " + std::to_string(st.substeps) + " sub-steps, " +
                    std::to_string(st.rejections) + " rejected");
  if (const MechanicalSystem* mech = sys.mechanical()) {
    const bool swinging = mech->swing().activeAt(sys.time());
    const bool wind = mech->find<Wind>() != nullptr;
    lines.push_back(std::string("swing ") + (swinging ? "ON" : "off") + "   wind " +
                    (wind ? "ON" : "off"));
  }
  if (paused) lines.push_back("PAUSED");
  return lines;
}

std::string hudAlert(const Simulation& sim, bool window) {
  if (sim.divergence()) return *sim.divergence() + (window ? "  (press r to reset)" : "");
  if (sim.warning()) return "warning: " + *sim.warning();
  return {};
}

}  // namespace a3::app
