#include "overlay_style.h"

#include <algorithm>
#include <cmath>

namespace a3::render {

namespace {
// The longest arrow and the contact normals, as fractions of the camera's distance: long
// enough to read, short enough to stay near the cloth.
constexpr double kArrowReach = 0.15;
constexpr double kNormalLength = 0.025;

double largestColumn(const Eigen::Matrix3Xd& m) {
  return m.cols() > 0 ? m.colwise().norm().maxCoeff() : 0.0;
}
}  // namespace

void strainColour(double stretch, double scale, float* rgb) {
  static const float ramp[9][3] = {
      {0.15f, 0.30f, 1.00f}, {0.10f, 0.85f, 0.95f}, {0.20f, 0.85f, 0.25f},
      {0.98f, 0.88f, 0.15f}, {0.95f, 0.12f, 0.10f}, {0.88f, 0.11f, 0.31f},
      {0.81f, 0.11f, 0.52f}, {0.74f, 0.12f, 0.73f}, {0.62f, 0.15f, 0.95f}};
  const double t = scale > 0 ? std::clamp(stretch / scale, 0.0, 2.0) : 0.0;
  // Linear between the ramp's stops at t = k/4.
  const double u = 4.0 * t;
  const int k = std::min(7, int(u));
  const float f = float(u - k);
  for (int c = 0; c < 3; ++c) rgb[c] = ramp[k][c] + f * (ramp[k + 1][c] - ramp[k][c]);
}

void strainColours(const OverlayData& overlays, std::vector<float>& rgb) {
  rgb.resize(std::size_t(3 * overlays.strain.size()));
  for (Eigen::Index i = 0; i < overlays.strain.size(); ++i)
    strainColour(overlays.strain[i], overlays.strainScale, &rgb[std::size_t(3 * i)]);
}

double arrowScale(double largest, double reach) {
  if (!(largest > 0) || !(reach > 0) || !std::isfinite(largest)) return 0.0;
  const double s = reach / largest;
  const double decade = std::pow(10.0, std::floor(std::log10(s)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= s * (1 + 1e-12)) return m * decade;
  return decade;
}

OverlayScales overlayScales(const OverlayData& overlays, double distance) {
  OverlayScales s;
  s.largestForce = largestColumn(overlays.constraintForces);
  s.force = arrowScale(s.largestForce, kArrowReach * distance);
  s.largestVelocity = largestColumn(overlays.velocities);
  s.velocity = arrowScale(s.largestVelocity, kArrowReach * distance);
  s.normalLength = kNormalLength * distance;
  return s;
}

}  // namespace a3::render
