#pragma once
// Draws a Geometry with legacy fixed-function OpenGL: particles, springs coloured by kind, the
// cloth smooth-shaded (two-sided lighting, per-vertex normals, optionally a checker texture in
// its (u, v) coordinates) or as a wireframe, the floor with the planar shadows of what stands
// over it, the scene's spheres, a particle's trail and a reference curve. It calls GL only: no
// GLU, no GLUT, and links no GL library itself (the executable provides one: libGL through
// GLUT, or OSMesa). The debug overlays (Geometry::overlays): the cloth, or the springs, coloured
// by strain, and overlay_painter.h's contacts and arrows over everything.

#include <optional>
#include <vector>

#include "a3/geometry.h"
#include "checker_texture.h"
#include "overlay_painter.h"
#include "silhouette_edges.h"
#include "view.h"

namespace a3::render {

/// Which spring kinds the wireframe shows: a bit per SpringKind.
enum SpringKinds : unsigned {
  kStructuralSprings = 1u << unsigned(SpringKind::kStructural),
  kShearSprings = 1u << unsigned(SpringKind::kShear),
  kFlexSprings = 1u << unsigned(SpringKind::kFlex),
  kOtherSprings = 1u << unsigned(SpringKind::kOther),
  kAllSprings = kStructuralSprings | kShearSprings | kFlexSprings | kOtherSprings,
};

struct DrawOptions {
  bool wireframe = false;  ///< springs and particles instead of the shaded surface
  int highlight = -1;      ///< particle whose springs are highlighted (--show-springs), or -1
  /// Height of the floor drawn when the scene has no floor collider.
  double referenceFloor = -2.0;
  bool shadows = true;  ///< planar shadows of the surface, spheres, springs and particles
  unsigned springKinds = kAllSprings;  ///< the kinds the wireframe shows
  /// Per-point (u, v) coordinates of the surface (one column per point), or nullptr; with
  /// checker set the surface is textured with CheckerTexture in them.
  const Eigen::Matrix2Xd* texCoords = nullptr;
  bool checker = false;
  /// Past positions of one particle, oldest first: drawn as a line fading into the past.
  const std::vector<Eigen::Vector3d>* trail = nullptr;
  /// A closed reference curve (the simple system's exact circle), or nullptr.
  const std::vector<Eigen::Vector3d>* reference = nullptr;
  /// Anti-aliased outlines at the cost of a few lines: the cloth's silhouette edges, the
  /// spheres' outlines and the floor's cell edges drawn over them as smoothed lines, and the
  /// wireframe's springs smoothed (the window's anti-aliasing).
  bool smoothEdges = false;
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
  void drawFloor(double y, const Eigen::Vector3d& around, bool smoothEdges);
  /// Everything over the floor flattened onto it along shadowLight(), in translucent black.
  void drawShadows(const Geometry& g, double floorY, const DrawOptions& options);
  void drawSurface(const Geometry& g, const DrawOptions& options);
  /// The springs of the kinds asked for when all (flex wide beneath, shear, then structural
  /// thin on top, so that collinear kinds stay apart), then the highlighted particle's springs
  /// wider and orange.
  void drawSegments(const Geometry& g, bool all, int highlight, unsigned kinds, bool smooth);
  void drawPoints(const Geometry& g, bool pinnedOnly, int highlight);
  void drawSphere(const SphereShape& s, bool smoothEdges);
  void drawSphereMesh();
  void drawCurves(const DrawOptions& options);
  /// Geometry::guides (a bead's wire), as thin grey lines.
  void drawGuides(const Geometry& g);

  // Scratch arrays reused from frame to frame.
  std::vector<float> lineVertices_, lineColours_;
  std::vector<float> pointVertices_, pointColours_;
  std::vector<float> texCoords_;
  std::vector<float> strainRgb_;  ///< per point, when the strain overlay is on
  // A unit sphere as triangle strips, wound counter-clockwise seen from outside: positions
  // double as (outward) normals.
  std::vector<float> sphere_;
  int sphereStacks_ = 0, sphereSlices_ = 0;
  float pointScale_ = 1.0f;  ///< particle size relative to a 600-pixel-high picture
  CheckerTexture checker_;
  OverlayPainter overlays_;
  SilhouetteEdges silhouette_;
  std::vector<unsigned> edgeIndices_;              ///< the surface's silhouette edges, scratch
  Eigen::Vector3d eye_ = Eigen::Vector3d::Zero();  ///< of the view being drawn
};

}  // namespace a3::render
