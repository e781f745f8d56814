#pragma once
// A divergence that the state bound and the springs' tear check miss: energy that grows while
// every coordinate and every spring stays within bounds (a strain limit's sweeps that
// overshoot, a solver that feeds a mode).

#include <Eigen/Core>
#include <optional>
#include <string>

namespace a3 {

class MechanicalSystem;

/// The energy balance of a mechanical system. E = ½ Σ m v² + Σ U (its effects' potentials)
/// changes only by the work W of its sources, the pins moving on their prescribed paths and the
/// forces with a powerBound (the wind), less what drag, damping, friction, collisions and the
/// strain limit take: E(t) <= E(0) + W(t) for the exact motion, and a run that is right
/// exceeds it only by its solver's error. The check allows kSlack times the scene's energy
/// scale S = max(M |g| (L + 1) + |E(0) - U_g(0)|, M · 1 m²/s²), with M the free particles'
/// mass, L the diagonal of their bounding box at the start and U_g gravity's potential: the
/// energy of lifting the scene over its own size and a metre more, plus the kinetic and
/// elastic energy it starts with, or at least that of moving at 1 m/s. A run within the
/// balance keeps its particles' mean speed below √(2 (E(0) + W + kSlack S) / M); one that
/// feeds itself passes it and stays beyond, and is stopped once it has been beyond for
/// kPersist of simulated time. A projection's one-time correction passes it for a moment and
/// is not a divergence: a cloth collapsed onto one point unfolds within hundredths of a second
/// (its strain limit's velocity correction Δx / h gives it 30 to 13,000 times S, gone by
/// 0.04 s).
///
/// The balance is checked after the first step that ends kInterval or more of simulated time
/// after the last check (so its cost, a potential energy, is a small part of a frame's steps),
/// and W summed then: the pins' part as the change of U that moving the pins from
/// where they were then to where they are makes at the current positions, the forces' part as
/// their power bound times the time between.
class EnergyCheck {
 public:
  static constexpr double kSlack = 10.0;
  static constexpr double kInterval = 1.0 / 60;  ///< seconds
  static constexpr double kPersist = 0.25;       ///< seconds

  /// Starts the balance from the system's current state.
  void start(const MechanicalSystem& s);
  /// After a step: why the energy is beyond the balance, or nothing. Allocates nothing once
  /// started (its scratch is sized then).
  std::optional<std::string> afterStep(const MechanicalSystem& s);
  /// The largest (E - E(0) - W) / S found so far: how close a run came to the bound kSlack.
  double largestExcess() const { return largest_; }

 private:
  double e0_ = 0.0, work_ = 0.0, scale_ = 0.0, largest_ = 0.0;
  double since_ = 0.0;  ///< the time of the last check
  bool above_ = false;  ///< the excess is beyond kSlack, since aboveSince_
  double aboveSince_ = 0.0;
  bool free_ = false;  ///< some particle is free (else nothing can gain energy but the pins)
  Eigen::Matrix3Xd scratch_;
};

}  // namespace a3
