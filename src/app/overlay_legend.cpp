#include "overlay_legend.h"

#include <cstdio>

#include "overlay_style.h"
#include "printf_text.h"

namespace a3::app {

namespace {

/// "1 N = 0.05 m of arrow, largest 6.87 N", or "none" when every arrow has length 0.
std::string arrowLegend(double scale, double largest, const char* unit) {
  if (!(scale > 0)) return std::string("none (all 0 ") + unit + ")";
  char buf[160];
  std::snprintf(buf, sizeof buf, "1 %s = %g m of arrow, largest %.3g %s", unit, scale, largest,
                unit);
  return buf;
}

}  // namespace

std::vector<std::string> overlayLegend(const OverlayData& o, unsigned which, double distance) {
  std::vector<std::string> lines;
  const render::OverlayScales s = render::overlayScales(o, distance);
  if (which & kStrainOverlay) {
    if (o.strain.size() == 0) {
      lines.push_back("strain: this scene has no springs to measure");
    } else {
      const double top = 100 * o.strainScale;
      lines.push_back(
          printfText("strain |d|/r-1: blue 0%%, cyan %.3g%%, green %.3g%%, yellow %.3g%%", top / 4,
                     top / 2, 3 * top / 4) +
          printfText(", red %.3g%%, purple %.3g%% and over (largest %.3g%%)", top, 2 * top,
                     100 * o.strain.maxCoeff()));
    }
  }
  if (which & kContactOverlay)
    lines.push_back(printfText("contacts (green, normals %.2g m): %.0f", s.normalLength,
                               double(o.contacts.size())));
  if (which & kForceOverlay)
    lines.push_back(o.constraintForces.cols() == 0
                        ? std::string("forces: this scene has no rigid constraints")
                        : "forces J^T lambda (orange): " +
                              arrowLegend(s.force, s.largestForce, "N"));
  if (which & kVelocityOverlay)
    lines.push_back(o.velocities.cols() == 0
                        ? std::string("velocities: this system has none to show")
                        : "velocities (light blue): " +
                              arrowLegend(s.velocity, s.largestVelocity, "m/s"));
  return lines;
}

}  // namespace a3::app
