#pragma once
// Draws the debug overlays that are not a colouring of the cloth (renderer.cpp colours the
// cloth by strain): the contacts as points with short lines along their normals, the rigid
// constraints' forces and the velocities as arrows, at the scales of overlay_style.h.

#include <vector>

#include "a3/geometry.h"
#include "view.h"

namespace a3::render {

class OverlayPainter {
 public:
  /// Draws g.overlays over the scene drawn with `view` (its matrices loaded); pointScale is
  /// the particles' size relative to a 600-pixel-high picture.
  void draw(const Geometry& g, const View& view, float pointScale);

 private:
  /// Arrows p_i → p_i + scale a_i, each with a two-line head facing the eye.
  void addArrows(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& a, double scale,
                 const Eigen::Vector3d& eye);
  void flushLines(const float* rgb, float width);

  std::vector<float> vertices_;  ///< scratch reused from frame to frame
};

}  // namespace a3::render
