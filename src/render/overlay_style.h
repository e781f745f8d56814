#pragma once
// How the debug overlays map their data to the picture: the strain's colours, the arrows'
// lengths, the contact normals' length. Pure functions (no GL), shared by the renderer and the
// HUD's legend so that the legend states the scale the picture uses.

#include <vector>

#include "a3/geometry.h"

namespace a3::render {

/// The colour of stretch e on a scale whose red is `scale` (the limit): t = clamp(e / scale, 0,
/// 2) runs blue (0), cyan (1/4), green (1/2), yellow (3/4), red (1), then purple (2: twice the
/// limit and beyond), so that a cloth held at its limit reads apart from one past it.
void strainColour(double stretch, double scale, float* rgb);
/// rgb per particle (3 floats each) of the overlay's strain.
void strainColours(const OverlayData& overlays, std::vector<float>& rgb);

/// Metres of arrow per unit of the quantity: the largest arrow at most `reach` metres long,
/// s = reach / largest rounded down to 1, 2 or 5 times a power of ten (0 when largest is 0).
double arrowScale(double largest, double reach);

/// The scales the overlays are drawn at, for a camera `distance` from its target.
struct OverlayScales {
  double force = 0.0;         ///< metres of arrow per newton
  double largestForce = 0.0;  ///< N
  double velocity = 0.0;      ///< metres of arrow per m/s
  double largestVelocity = 0.0;
  double normalLength = 0.0;  ///< metres, the contact normals' lines
};
OverlayScales overlayScales(const OverlayData& overlays, double distance);

}  // namespace a3::render
