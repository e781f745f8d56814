#include "overlay_painter.h"

#include <GL/gl.h>

#include <algorithm>

#include "overlay_style.h"

namespace a3::render {

namespace {
const float kContactGreen[3] = {0.25f, 1.0f, 0.35f};
const float kForceOrange[3] = {1.0f, 0.55f, 0.1f};
const float kVelocityBlue[3] = {0.55f, 0.75f, 1.0f};

void push(std::vector<float>& out, const Eigen::Vector3d& p) {
  out.push_back(float(p.x()));
  out.push_back(float(p.y()));
  out.push_back(float(p.z()));
}
}  // namespace

void OverlayPainter::draw(const Geometry& g, const View& view, float pointScale) {
  const OverlayData& o = g.overlays;
  if (o.contacts.empty() && o.constraintForces.cols() == 0 && o.velocities.cols() == 0) return;
  const OverlayScales s = overlayScales(o, (view.eye - view.target).norm());
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_BLEND);
  // Drawn a hair nearer than the surface they sit on, so that they stay on top of it.
  glDepthRange(0.0, 0.999);
  glEnableClientState(GL_VERTEX_ARRAY);
  const float width = 1.5f * std::max(1.0f, pointScale);
  if (!o.contacts.empty()) {
    vertices_.clear();
    for (const Contact& c : o.contacts) {
      push(vertices_, c.point);
      push(vertices_, c.point + s.normalLength * c.normal);
    }
    flushLines(kContactGreen, width);
    glPointSize(5.0f * pointScale);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), vertices_.data());  // the lines' first ends
    glDrawArrays(GL_POINTS, 0, GLsizei(o.contacts.size()));
    glPointSize(1.0f);
  }
  if (o.constraintForces.cols() == g.points.cols() && s.force > 0) {
    vertices_.clear();
    addArrows(g.points, o.constraintForces, s.force, view.eye);
    flushLines(kForceOrange, width + 0.5f);
  }
  if (o.velocities.cols() == g.points.cols() && s.velocity > 0) {
    vertices_.clear();
    addArrows(g.points, o.velocities, s.velocity, view.eye);
    flushLines(kVelocityBlue, width);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glLineWidth(1.0f);
  glDepthRange(0.0, 1.0);
}

void OverlayPainter::addArrows(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& a,
                               double scale, const Eigen::Vector3d& eye) {
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d p = points.col(i), d = scale * a.col(i);
    const double length = d.norm();
    if (!(length > 1e-9 * scale)) continue;  // no arrow for a zero vector
    const Eigen::Vector3d tip = p + d;
    // The head lies in the plane through the arrow that faces the eye.
    Eigen::Vector3d side = d.cross(eye - tip);
    if (!(side.norm() > 0)) side = d.unitOrthogonal();
    side = 0.12 * length * side.normalized();
    const Eigen::Vector3d back = tip - 0.25 * d;
    push(vertices_, p);
    push(vertices_, tip);
    push(vertices_, tip);
    push(vertices_, back + side);
    push(vertices_, tip);
    push(vertices_, back - side);
  }
}

void OverlayPainter::flushLines(const float* rgb, float width) {
  if (vertices_.empty()) return;
  glColor3fv(rgb);
  glLineWidth(width);
  glVertexPointer(3, GL_FLOAT, 0, vertices_.data());
  glDrawArrays(GL_LINES, 0, GLsizei(vertices_.size() / 3));
}

}  // namespace a3::render
