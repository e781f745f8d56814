#include "picture_state.h"

#include "simple_lesson.h"
#include "surface_uv.h"

namespace a3::app {

PictureState::PictureState(bool trail) : trail_(trail) {}

void PictureState::reset(const ParticleSystem& system) {
  orbit_ = exactOrbit(system);
  simple_ = !orbit_.empty();
  uv_ = surfaceCoordinates(system);
  tracked_ = defaultTrailParticle(system.particleCount());
  path_.clear();
  energy_.clear();
  radius_.clear();
  record(system);
}

void PictureState::record(const ParticleSystem& system) {
  const double t = system.time();
  if (trailShown() && tracked_ < system.particleCount())
    path_.record(system.particlePositions(system.state()).col(tracked_));
  energy_.record(t, system.energy(system.state(), t));
  if (auto drift = radiusDrift(system)) radius_.record(t, *drift);
}

render::DrawOptions PictureState::drawOptions(render::DrawOptions base) {
  if (trailShown() && !path_.empty()) base.trail = &path_.points();
  if (simple_) base.reference = &orbit_;
  if (uv_) base.texCoords = &*uv_;
  return base;
}

std::vector<render::PlotCurve> PictureState::plot() const {
  std::vector<render::PlotCurve> curves;
  render::PlotCurve e;
  e.label = simple_ ? "r^2/2" : "energy";
  e.unit = simple_ ? "" : "J";
  e.samples.assign(energy_.samples().begin(), energy_.samples().end());
  e.rgb[0] = 1.0f, e.rgb[1] = 0.85f, e.rgb[2] = 0.3f;
  curves.push_back(std::move(e));
  if (simple_) {
    render::PlotCurve r;
    r.label = "|x| - r0";
    r.samples.assign(radius_.samples().begin(), radius_.samples().end());
    r.rgb[0] = 0.55f, r.rgb[1] = 0.9f, r.rgb[2] = 0.55f;
    curves.push_back(std::move(r));
  }
  return curves;
}

std::vector<Eigen::Vector3d> PictureState::mustSee() {
  std::vector<Eigen::Vector3d> points;
  if (!simple_) return points;
  points = orbit_;
  const auto& trail = path_.points();
  points.insert(points.end(), trail.begin(), trail.end());
  return points;
}

}  // namespace a3::app
