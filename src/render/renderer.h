#pragma once
// Draws a Geometry with legacy fixed-function OpenGL: particles, springs coloured by kind, the
// cloth smooth-shaded (two-sided lighting, per-vertex normals) or as a wireframe, the floor and
// the scene's spheres. It calls GL only: no GLU, no GLUT, and links no GL library itself (the
// executable provides one: libGL through GLUT, or OSMesa).

#include <optional>
#include <vector>

#include "a3/geometry.h"
#include "view.h"

namespace a3::render {

struct DrawOptions {
  bool wireframe = false;  ///< springs and particles instead of the shaded surface
  int highlight = -1;      ///< particle whose springs are highlighted (--show-springs), or -1
  /// Height of the floor drawn when the scene has no floor collider.
  double referenceFloor = -2.0;
};

/// Height of the reference floor for a camera: below the scene, far enough not to cut it.
double referenceFloorFor(const CameraSpec& camera);

class Renderer {
 public:
  Renderer();
  /// Clears the current framebuffer and draws g as seen by view (viewport = view's size).
  void draw(const Geometry& g, const View& view, const DrawOptions& options);

 private:
  void setUpLights();
  void drawFloor(double y, const Eigen::Vector3d& around);
  void drawSurface(const Geometry& g);
  /// Every spring when all, then the highlighted particle's springs wider and orange.
  void drawSegments(const Geometry& g, bool all, int highlight);
  void drawPoints(const Geometry& g, bool pinnedOnly, int highlight);
  void drawSphere(const SphereShape& s);

  // Scratch arrays reused from frame to frame.
  std::vector<float> lineVertices_, lineColours_;
  std::vector<float> pointVertices_, pointColours_;
  // A unit sphere as triangle strips: positions double as normals.
  std::vector<float> sphere_;
  int sphereStacks_ = 0, sphereSlices_ = 0;
  float pointScale_ = 1.0f;  ///< particle size relative to a 600-pixel-high picture
};

}  // namespace a3::render
