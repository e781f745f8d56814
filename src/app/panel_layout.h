#pragma once
// Where the panel goes: a column along the window's left side, as wide as its font is large,
// with the scene in the rest. No ImGui here (the tests read the numbers too).

#include <algorithm>
#include <cmath>

#include "scene/camera.h"

namespace a3::app {

/// The panel's background, opaque (the scene's clear colour is darker and bluer).
inline constexpr float kPanelBackground[3] = {0.16f, 0.17f, 0.20f};

/// The panel's font and sizes relative to ImGui's defaults: 1 up to 899 pixels high, 2 up to
/// 1499, ... (whole numbers keep the default bitmap font crisp), and no more than lets the panel
/// take at most 45% of the width.
inline float panelScale(int width, int height) {
  const float byHeight = std::round(float(height) / 600.0f);
  const float byWidth = std::floor(0.45f * float(width) / 330.0f);
  return std::max(1.0f, std::min(byHeight, byWidth));
}

/// The panel's width in pixels: 330 per unit of scale, at most 45% of the window.
inline int panelWidth(int width, int height) {
  return std::min(int(330.0f * panelScale(width, height)), width * 45 / 100);
}

/// The camera for the scene beside the panel, sceneWidth of the window's width pixels: its
/// vertical field widened so that it sees across what it would across the whole window,
/// tan(fovy' / 2) sceneWidth = tan(fovy / 2) width (the scene smaller, not cut).
inline CameraSpec besidePanel(CameraSpec camera, int width, int sceneWidth) {
  if (sceneWidth >= width || sceneWidth < 1) return camera;
  const double half = camera.fovy * 3.14159265358979323846 / 360.0;
  const double widened = std::atan(std::tan(half) * double(width) / double(sceneWidth));
  camera.fovy = widened * 360.0 / 3.14159265358979323846;
  return camera;
}

}  // namespace a3::app
