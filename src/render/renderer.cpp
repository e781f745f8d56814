#include "renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "overlay_style.h"
#include "shadow.h"

namespace a3::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

void colourOf(SpringKind kind, float* rgb) {
  switch (kind) {
    case SpringKind::kStructural:
      rgb[0] = 0.92f, rgb[1] = 0.92f, rgb[2] = 0.92f;
      return;
    case SpringKind::kShear:
      rgb[0] = 0.30f, rgb[1] = 0.85f, rgb[2] = 0.35f;
      return;
    case SpringKind::kFlex:
      rgb[0] = 0.35f, rgb[1] = 0.55f, rgb[2] = 1.00f;
      return;
    case SpringKind::kOther:
      rgb[0] = 1.00f, rgb[1] = 0.80f, rgb[2] = 0.30f;
      return;
  }
}

void material(const float* diffuse, const float* specular, float shininess) {
  const float ambient[4] = {diffuse[0] * 0.35f, diffuse[1] * 0.35f, diffuse[2] * 0.35f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

/// Lines drawn from here on are smoothed: their edge pixels blended by coverage over what is
/// behind them, without writing depth (edgeLinesEnd undoes it).
void edgeLinesBegin(float width) {
  glEnable(GL_LINE_SMOOTH);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glLineWidth(width);
}

void edgeLinesEnd() {
  glLineWidth(1.0f);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_LINE_SMOOTH);
}

static_assert(sizeof(Eigen::Vector3i) == 3 * sizeof(int), "triangles must be packed index triples");

}  // namespace

double referenceFloorFor(const CameraSpec& camera) {
  return camera.target.y() - 0.4 * camera.distance;
}

Renderer::Renderer() {
  // Unit sphere, stacks × slices: each stack is one strip of (slices + 1) vertex pairs, the
  // lower ring's vertex first. With P(θ, φ) = (sin θ cos φ, cos θ, sin θ sin φ) the strip's
  // first triangle (P(θ+dθ, φ), P(θ, φ), P(θ+dθ, φ+dφ)) has the normal
  // -∂P/∂θ × ∂P/∂φ = sin θ P: counter-clockwise seen from outside, so the front face is the
  // outside, where the normals (= positions) point. (The other order made two-sided lighting
  // flip them: a dark sphere with a lit rim.)
  sphereStacks_ = 16;
  sphereSlices_ = 32;
  for (int i = 0; i < sphereStacks_; ++i) {
    for (int j = 0; j <= sphereSlices_; ++j) {
      const double phi = 2 * kPi * j / sphereSlices_;
      for (int k = 1; k >= 0; --k) {
        const double theta = kPi * (i + k) / sphereStacks_;
        sphere_.push_back(float(std::sin(theta) * std::cos(phi)));
        sphere_.push_back(float(std::cos(theta)));
        sphere_.push_back(float(std::sin(theta) * std::sin(phi)));
      }
    }
  }
}

void Renderer::setUpLights() {
  // Lights are placed in eye space (identity modelview): a key light above-left behind the
  // viewer, a dimmer fill from the right, so the cloth reads the same from every orbit angle.
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const float keyPos[4] = {-0.5f, 0.8f, 1.0f, 0.0f};
  const float keyDiffuse[4] = {0.85f, 0.85f, 0.85f, 1};
  const float keySpecular[4] = {0.4f, 0.4f, 0.4f, 1};
  const float fillPos[4] = {1.0f, 0.2f, 0.6f, 0.0f};
  const float fillDiffuse[4] = {0.3f, 0.3f, 0.32f, 1};
  const float black[4] = {0, 0, 0, 1};
  const float ambient[4] = {0.25f, 0.25f, 0.25f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, keyPos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, keyDiffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, keySpecular);
  glLightfv(GL_LIGHT0, GL_AMBIENT, black);
  glLightfv(GL_LIGHT1, GL_POSITION, fillPos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fillDiffuse);
  glLightfv(GL_LIGHT1, GL_SPECULAR, black);
  glLightfv(GL_LIGHT1, GL_AMBIENT, black);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
}

void Renderer::draw(const Geometry& g, const View& view, const DrawOptions& options) {
  glViewport(view.left, 0, view.width, view.height);
  glClearColor(0.08f, 0.09f, 0.12f, 1.0f);  // the fog's colour below
  glClearDepth(1.0);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_TEXTURE_2D);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_NORMALIZE);
  setUpLights();

  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(view.projection.data());  // Eigen is column-major, as GL expects
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.view.data());

  // Linear fog in the background colour, starting well behind the scene.
  const float background[4] = {0.08f, 0.09f, 0.12f, 1.0f};
  const double toTarget = (view.eye - view.target).norm();
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogfv(GL_FOG_COLOR, background);
  glFogf(GL_FOG_START, float(toTarget + 3.0));
  glFogf(GL_FOG_END, float(3.0 * toTarget + 12.0));
  pointScale_ = float(std::clamp(view.height / 600.0, 0.6, 2.0));
  eye_ = view.eye;

  const Eigen::Vector3d centre =
      g.points.cols() > 0 ? Eigen::Vector3d(g.points.rowwise().mean()) : Eigen::Vector3d::Zero();
  const double floorY = g.floorHeight ? *g.floorHeight : options.referenceFloor;
  drawFloor(floorY, centre, options.smoothEdges);
  if (options.shadows) drawShadows(g, floorY, options);
  for (const SphereShape& s : g.spheres) drawSphere(s, options.smoothEdges);

  const bool surface = !options.wireframe && !g.triangles.empty();
  if (surface) drawSurface(g, options);
  // The shaded cloth hides its springs, except those --show-springs asks for.
  if (!surface || options.highlight >= 0)
    drawSegments(g, !surface, options.highlight, options.springKinds, options.smoothEdges);
  drawGuides(g);
  drawCurves(options);
  drawPoints(g, surface, options.highlight);
  glDisable(GL_FOG);
  overlays_.draw(g, view, pointScale_);
}

void Renderer::drawFloor(double y, const Eigen::Vector3d& around, bool smoothEdges) {
  // A quiet grey checkerboard 40 × 40 units around the scene's centre, lit from above: two
  // neutral greys, darker than the cloth and without colour, far enough apart to read
  // distance, height and a turn of the camera. Fog (below) fades its far part into the
  // background so it has no visible edge.
  glEnable(GL_LIGHTING);
  const float dark[4] = {0.27f, 0.28f, 0.30f, 1}, light[4] = {0.45f, 0.46f, 0.48f, 1};
  const float specular[4] = {0, 0, 0, 1};
  // Cells are fixed in the world (cell (ix, iz) covers [ix, ix + 1] × [iz, iz + 1], dark when
  // ix + iz is odd): only which of them are drawn follows the scene, so a centre that moves by
  // round-off across a cell boundary does not swap the colours.
  const int cells = 40;
  const long ix0 = std::lround(std::floor(around.x())) - cells / 2,
             iz0 = std::lround(std::floor(around.z())) - cells / 2;
  // Pulled back in depth a little so particles, springs and shadows lying on it stay visible.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glNormal3f(0, 1, 0);
  for (long ix = ix0; ix < ix0 + cells; ++ix) {
    for (long iz = iz0; iz < iz0 + cells; ++iz) {
      material((ix + iz) % 2 != 0 ? dark : light, specular, 1);
      const double size = 1.0, x = double(ix), z = double(iz);
      glBegin(GL_QUADS);
      glVertex3d(x, y, z);
      glVertex3d(x, y, z + size);
      glVertex3d(x + size, y, z + size);
      glVertex3d(x + size, y, z);
      glEnd();
    }
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (!smoothEdges) return;
  // The cells' inner edges as smoothed lines in the two greys' mean: a pixel the edge crosses
  // takes its share of each. (The polygon offset keeps the floor behind them.)
  float mean[4];
  for (int c = 0; c < 4; ++c) mean[c] = 0.5f * (dark[c] + light[c]);
  material(mean, specular, 1);
  edgeLinesBegin(1.0f);
  glBegin(GL_LINES);
  for (long k = 1; k < cells; ++k) {
    const double x = double(ix0 + k), z = double(iz0 + k);
    glVertex3d(x, y, double(iz0));
    glVertex3d(x, y, double(iz0 + cells));
    glVertex3d(double(ix0), y, z);
    glVertex3d(double(ix0 + cells), y, z);
  }
  glEnd();
  edgeLinesEnd();
}

void Renderer::drawShadows(const Geometry& g, double floorY, const DrawOptions& options) {
  // Translucent black, each floor pixel darkened once however many layers of cloth lie over
  // it: the stencil counts the layers and lets only the first one through. No depth writes:
  // the shadow lies on the floor (in front of it by the floor's polygon offset) and whatever
  // is drawn later over it stays visible.
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glColor4f(0.0f, 0.0f, 0.0f, 0.45f);
  glPushMatrix();
  glMultMatrixd(planarShadow(shadowLight(), floorY).data());
  for (const SphereShape& s : g.spheres) {
    glPushMatrix();
    glTranslated(s.center.x(), s.center.y(), s.center.z());
    glScaled(s.radius, s.radius, s.radius);
    drawSphereMesh();
    glPopMatrix();
  }
  const bool surface = !options.wireframe && !g.triangles.empty();
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_DOUBLE, 0, g.points.data());
  if (surface) {
    glDrawElements(GL_TRIANGLES, GLsizei(3 * g.triangles.size()), GL_UNSIGNED_INT,
                   g.triangles.data());
  } else {
    glLineWidth(g.triangles.empty() ? 3.0f : 1.0f);
    glBegin(GL_LINES);
    for (const Segment& s : g.segments) {
      glArrayElement(s.i);
      glArrayElement(s.j);
    }
    glEnd();
    glLineWidth(1.0f);
    glPointSize((g.triangles.empty() ? 10.0f : 5.0f) * pointScale_);
    glEnable(GL_POINT_SMOOTH);  // round, as the particles are
    glDrawArrays(GL_POINTS, 0, GLsizei(g.points.cols()));
    glDisable(GL_POINT_SMOOTH);
    glPointSize(1.0f);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopMatrix();
  glDisable(GL_STENCIL_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void Renderer::drawSphereMesh() {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, sphere_.data());
  glNormalPointer(GL_FLOAT, 0, sphere_.data());
  const int strip = 2 * (sphereSlices_ + 1);
  for (int i = 0; i < sphereStacks_; ++i) glDrawArrays(GL_TRIANGLE_STRIP, i * strip, strip);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void Renderer::drawSphere(const SphereShape& s, bool smoothEdges) {
  glEnable(GL_LIGHTING);
  const float yellow[4] = {0.9f, 0.8f, 0.1f, 1}, specular[4] = {0.5f, 0.5f, 0.4f, 1};
  material(yellow, specular, 40);
  glPushMatrix();
  glTranslated(s.center.x(), s.center.y(), s.center.z());
  glScaled(s.radius, s.radius, s.radius);
  drawSphereMesh();
  glPopMatrix();
  const Eigen::Vector3d toEye = eye_ - s.center;
  const double d2 = toEye.squaredNorm(), r2 = s.radius * s.radius;
  if (!smoothEdges || d2 <= r2) return;
  // The outline seen from the eye e at distance d from the centre c: the circle of centre
  // c + (r²/d²)(e - c) and radius r sqrt(1 - r²/d²) across e - c, lit with the sphere's
  // normals there.
  const Eigen::Vector3d w = toEye.normalized(), u = w.unitOrthogonal(), v = w.cross(u);
  const Eigen::Vector3d centre = s.center + (r2 / d2) * toEye;
  const double radius = s.radius * std::sqrt(1 - r2 / d2);
  edgeLinesBegin(1.0f);
  glBegin(GL_LINE_LOOP);
  const int n = 4 * sphereSlices_;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    const Eigen::Vector3d p = centre + radius * (std::cos(a) * u + std::sin(a) * v);
    const Eigen::Vector3d normal = (p - s.center) / s.radius;
    glNormal3d(normal.x(), normal.y(), normal.z());
    glVertex3d(p.x(), p.y(), p.z());
  }
  glEnd();
  edgeLinesEnd();
}

void Renderer::drawSurface(const Geometry& g, const DrawOptions& options) {
  // White cloth, lit on both sides with the per-vertex normals (GL flips them for back faces);
  // with the checker, the texture's colour times the lighting (GL_MODULATE).
  glEnable(GL_LIGHTING);
  const float white[4] = {0.92f, 0.92f, 0.92f, 1}, specular[4] = {0.25f, 0.25f, 0.25f, 1};
  material(white, specular, 30);
  const bool textured =
      options.checker && options.texCoords && options.texCoords->cols() == g.points.cols();
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_DOUBLE, 0, g.points.data());
  glNormalPointer(GL_DOUBLE, 0, g.normals.data());
  // The strain overlay: the material's colour per vertex, lit as the white cloth is.
  const bool strained = g.overlays.strain.size() == g.points.cols();
  if (strained) {
    strainColours(g.overlays, strainRgb_);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, strainRgb_.data());
  }
  if (textured) {
    // The texture holds 2 × 2 squares: (u, v) ∈ [0, 1]² is scaled to kCells / 2 periods.
    texCoords_.resize(std::size_t(2 * g.points.cols()));
    const double scale = CheckerTexture::kCells / 2.0;
    for (Eigen::Index i = 0; i < g.points.cols(); ++i) {
      texCoords_[2 * i] = float(scale * (*options.texCoords)(0, i));
      texCoords_[2 * i + 1] = float(scale * (*options.texCoords)(1, i));
    }
    glEnable(GL_TEXTURE_2D);
    checker_.bind();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, texCoords_.data());
  }
  glDrawElements(GL_TRIANGLES, GLsizei(3 * g.triangles.size()), GL_UNSIGNED_INT,
                 g.triangles.data());
  if (options.smoothEdges) {
    // The outline, over the surface's own edge pixels, in the surface's colours and light.
    silhouette_.find(g.points, g.triangles, eye_, edgeIndices_);
    edgeLinesBegin(1.0f);
    glDrawElements(GL_LINES, GLsizei(edgeIndices_.size()), GL_UNSIGNED_INT, edgeIndices_.data());
    edgeLinesEnd();
  }
  if (textured) {
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisable(GL_TEXTURE_2D);
  }
  if (strained) {
    glDisableClientState(GL_COLOR_ARRAY);
    glDisable(GL_COLOR_MATERIAL);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void Renderer::drawSegments(const Geometry& g, bool all, int highlight, unsigned kinds,
                            bool smooth) {
  glDisable(GL_LIGHTING);
  if (smooth) {
    glEnable(GL_LINE_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  // Thin lines in a cloth's dense mesh, thicker ones for a few springs; a flex spring lies on
  // the two structural ones it spans, so it is drawn first and wider: a blue edge on each side
  // of the white line. Larger pictures get proportionally wider lines.
  const float base = (g.triangles.empty() ? 2.0f : 1.0f) * std::max(1.0f, pointScale_);
  struct Pass {
    SpringKind kind;
    float width;
  };
  const Pass passes[] = {{SpringKind::kFlex, base + 2.5f},
                         {SpringKind::kShear, base + 0.5f},
                         {SpringKind::kOther, base},
                         {SpringKind::kStructural, base}};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  auto flush = [&](float width) {
    if (lineVertices_.empty()) return;
    glVertexPointer(3, GL_FLOAT, 0, lineVertices_.data());
    glColorPointer(3, GL_FLOAT, 0, lineColours_.data());
    glLineWidth(width);
    glDrawArrays(GL_LINES, 0, GLsizei(lineVertices_.size() / 3));
  };
  // The strain overlay colours each end by its particle's stretch instead of by kind.
  const bool strained = g.overlays.strain.size() == g.points.cols();
  if (strained) strainColours(g.overlays, strainRgb_);
  auto add = [&](const Segment& s, const float* rgb) {
    for (int end : {s.i, s.j}) {
      for (int d = 0; d < 3; ++d) lineVertices_.push_back(float(g.points(d, end)));
      const float* c = strained ? &strainRgb_[std::size_t(3 * end)] : rgb;
      lineColours_.insert(lineColours_.end(), c, c + 3);
    }
  };
  for (const Pass& pass : passes) {
    if (!all || (kinds & (1u << unsigned(pass.kind))) == 0) continue;
    lineVertices_.clear();
    lineColours_.clear();
    float rgb[3];
    colourOf(pass.kind, rgb);
    for (const Segment& s : g.segments)
      if (s.kind == pass.kind) add(s, rgb);
    flush(pass.width);
  }
  if (highlight >= 0) {
    lineVertices_.clear();
    lineColours_.clear();
    const float orange[3] = {1.0f, 0.45f, 0.0f};
    for (const Segment& s : g.segments)
      if (s.i == highlight || s.j == highlight) add(s, orange);
    flush(base + 2.0f);
  }
  glLineWidth(1.0f);
  glDisable(GL_BLEND);
  glDisable(GL_LINE_SMOOTH);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void Renderer::drawCurves(const DrawOptions& options) {
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  const float scale = std::max(1.0f, pointScale_);
  if (options.reference && options.reference->size() > 1) {
    glColor4f(0.55f, 0.9f, 0.55f, 0.8f);
    glLineWidth(1.5f * scale);
    glBegin(GL_LINE_LOOP);
    for (const Eigen::Vector3d& p : *options.reference) glVertex3d(p.x(), p.y(), p.z());
    glEnd();
  }
  if (options.trail && options.trail->size() > 1) {
    // Opacity grows linearly from the oldest sample (0) to the newest (1).
    const std::size_t n = options.trail->size();
    glLineWidth(2.0f * scale);
    glBegin(GL_LINE_STRIP);
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d& p = (*options.trail)[k];
      glColor4f(1.0f, 0.62f, 0.15f, float(k + 1) / float(n));
      glVertex3d(p.x(), p.y(), p.z());
    }
    glEnd();
  }
  glLineWidth(1.0f);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void Renderer::drawGuides(const Geometry& g) {
  if (g.guides.empty() && g.anchors.empty()) return;
  glDisable(GL_LIGHTING);
  glColor3f(0.62f, 0.64f, 0.68f);
  glLineWidth(2.5f * std::max(1.0f, pointScale_));  // a rod reads as a rod, not a hairline
  glBegin(GL_LINES);
  for (const Eigen::Vector3d& p : g.guides) glVertex3d(p.x(), p.y(), p.z());
  glEnd();
  glLineWidth(1.0f);
  // The anchors: round marks, larger than the particles, in the guides' grey.
  glEnable(GL_POINT_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glPointSize(11.0f * pointScale_);
  glBegin(GL_POINTS);
  for (const Eigen::Vector3d& p : g.anchors) glVertex3d(p.x(), p.y(), p.z());
  glEnd();
  glPointSize(1.0f);
  glDisable(GL_BLEND);
  glDisable(GL_POINT_SMOOTH);
}

void Renderer::drawPoints(const Geometry& g, bool pinnedOnly, int highlight) {
  glDisable(GL_LIGHTING);
  // A particle sits at the end of its springs: drawn a hair nearer than they are, it stays on
  // top of them instead of fighting them in the depth buffer.
  glDepthRange(0.0, 0.9995);
  // Round points: smoothed, their edge blended into what lies behind.
  glEnable(GL_POINT_SMOOTH);
  glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  // Free particles cyan, pinned ones magenta and larger, the highlighted one orange.
  for (int pass = 0; pass < 3; ++pass) {
    pointVertices_.clear();
    for (Eigen::Index i = 0; i < g.points.cols(); ++i) {
      const bool pinned = i < Eigen::Index(g.pinned.size()) && g.pinned[i];
      const bool chosen = i == highlight;
      const bool inPass = pass == 0   ? (!pinned && !chosen && !pinnedOnly)
                          : pass == 1 ? (pinned && !chosen)
                                      : chosen;
      if (!inPass) continue;
      for (int d = 0; d < 3; ++d) pointVertices_.push_back(float(g.points(d, i)));
    }
    if (pointVertices_.empty()) continue;
    static const float colours[3][3] = {
        {0.3f, 0.9f, 1.0f}, {1.0f, 0.2f, 0.9f}, {1.0f, 0.45f, 0.0f}};
    // Larger when they are all there is to see (no cloth surface).
    const float sizes[3] = {g.triangles.empty() ? 10.0f : 5.0f, g.triangles.empty() ? 12.0f : 9.0f,
                            10.0f};
    glColor3fv(colours[pass]);
    glPointSize(sizes[pass] * pointScale_);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pointVertices_.data());
    glDrawArrays(GL_POINTS, 0, GLsizei(pointVertices_.size() / 3));
    glDisableClientState(GL_VERTEX_ARRAY);
  }
  glPointSize(1.0f);
  glDisable(GL_BLEND);
  glDisable(GL_POINT_SMOOTH);
  glDepthRange(0.0, 1.0);
}

}  // namespace a3::render
