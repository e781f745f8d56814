#pragma once
// The `s` key's swing: a prescribed, smooth motion of every pinned particle.

#include <Eigen/Core>
#include <limits>

namespace a3 {

/// Offset, velocity and acceleration of the pins at one time.
struct PinOffset {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
};

/// The swing's motion, and when a run swings by itself (a scene's "swing", --swing): the pins
/// start at `start` and are asked to stop at `stop` (the motion ends with that period); an
/// infinite time means never, so that by default only the `s` key swings them.
struct SwingParams {
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double amplitude = 0.6;  ///< metres
  double period = 2.0;     ///< seconds
  double start = kNever;
  double stop = kNever;
};

/// d(t) = A (1 - cos ω(t - t0)) / 2 · axis for t0 <= t < t1, zero otherwise. It starts and ends
/// at rest (d = 0, d' = 0), so switching it on or off never jerks the cloth: a stop request
/// takes effect at the end of the current period, t1 = t0 + ceil((t_req - t0) / T) T.
/// The offset is a pure function of t, so evalF stays pure.
class Swing {
 public:
  Swing(const Eigen::Vector3d& axis, double amplitude, double period);
  /// The motion of p, and its schedule from the start (what clear() returns to).
  explicit Swing(const SwingParams& p);

  void start(double t);           ///< begin swinging at t (no effect while already active)
  void requestStop(double t);     ///< finish the current period, then rest
  void toggle(double t);          ///< start, or request a stop when active
  bool activeAt(double t) const;  ///< swinging (not yet back at rest) at t
  void clear();                   ///< back to the schedule: never swung, without one (reset)

  PinOffset at(double t) const;

 private:
  Eigen::Vector3d axis_;
  double amplitude_;
  double period_;
  double t0_;
  double t1_;  ///< end of motion; +inf while swinging without a stop request
  bool started_ = false;
  double scheduledStart_ = SwingParams::kNever, scheduledStop_ = SwingParams::kNever;
};

}  // namespace a3
