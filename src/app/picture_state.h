#pragma once
// What the picture keeps from frame to frame besides the system's state: one particle's trail,
// the energy (and the simple system's radius) over the last seconds, the cloth's (u, v)
// coordinates, the simple system's exact orbit. Both front ends hold one.

#include <optional>
#include <vector>

#include "a3/particle_system.h"
#include "plot.h"
#include "renderer.h"
#include "series.h"
#include "trail.h"

namespace a3::app {

class PictureState {
 public:
  /// trail: draw a trail behind the tracked particle (always for the simple system).
  explicit PictureState(bool trail = false);

  /// A new system or a reset: forgets the past, takes the new system's coordinates and orbit.
  void reset(const ParticleSystem& system);
  /// After a step (or a frame): the tracked particle's position, the energy and the radius.
  void record(const ParticleSystem& system);

  /// base with the trail, the orbit and the (u, v) coordinates filled in (pointers into this).
  render::DrawOptions drawOptions(render::DrawOptions base);
  /// The plot's curves: the energy, and the simple system's radius.
  std::vector<render::PlotCurve> plot() const;
  double plotSeconds() const { return energy_.seconds(); }

  /// The `l` key: trail on / off (the simple system's stays on: it is the point of it).
  void toggleTrail() { trail_ = !trail_; }
  bool trailShown() const { return trail_ || simple_; }
  int trackedParticle() const { return tracked_; }
  /// Everything the view must show for the simple system: its orbit and its trail.
  std::vector<Eigen::Vector3d> mustSee();
  const std::optional<Eigen::Matrix2Xd>& texCoords() const { return uv_; }

 private:
  bool trail_;
  bool simple_ = false;
  int tracked_ = 0;
  Trail path_;
  Series energy_, radius_;
  std::optional<Eigen::Matrix2Xd> uv_;
  std::vector<Eigen::Vector3d> orbit_;
};

}  // namespace a3::app
