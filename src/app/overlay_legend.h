#pragma once
// The HUD's legend of the debug overlays: what each colour and arrow means, with its scale.

#include <string>
#include <vector>

#include "a3/geometry.h"

namespace a3::app {

/// One line per overlay of `which` (Overlay bits): the strain's colour scale with its numbers,
/// the contacts' count, the arrows' scale (for a camera `distance` from its target) and their
/// largest value; or what the scene lacks for it.
std::vector<std::string> overlayLegend(const OverlayData& overlays, unsigned which,
                                       double distance);

}  // namespace a3::app
