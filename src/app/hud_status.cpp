#include "hud_status.h"

#include <cstdio>

namespace a3::app {

namespace {
std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}
}  // namespace

std::vector<std::string> hudStatus(const Simulation& sim, char solver, const FrameTiming* timing,
                                   bool paused) {
  const ParticleSystem& sys = sim.system();
  std::vector<std::string> lines;
  lines.push_back("system " + std::string(sys.name()) + "   solver " + solver + " (" +
                  std::string(sim.stepper().name()) + ")   h " + format("%g", sim.stepSize()));
  lines.push_back(
      format("t %.3f s   energy %.5g J", sys.time(), sys.energy(sys.state(), sys.time())) +
      "   step " + std::to_string(sim.steps()));
  if (timing) {
    lines.push_back(format("%.0f steps/frame   %.3f ms/step   %.0f fps", timing->stepsPerFrame,
                           timing->msPerStep, timing->fps) +
                    (timing->behind ? "   (cannot keep up: slow motion)" : ""));
  }
  const StepStats& st = sim.stepper().lastStep();
  if (st.substeps != 1 || st.rejections != 0 || st.linearIterations != 0) {
    lines.push_back("last step: " + std::to_string(st.substeps) + " substeps, " +
                    std::to_string(st.rejections) + " rejected, " +
                    std::to_string(st.linearIterations) + " CG iterations");
  }
  if (paused) lines.push_back("PAUSED");
  return lines;
}

std::string hudAlert(const Simulation& sim) {
  if (sim.divergence()) return *sim.divergence() + "  (press r to reset)";
  if (sim.warning()) return "warning: " + *sim.warning();
  return {};
}

}  // namespace a3::app
