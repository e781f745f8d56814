#pragma once
// The seam between physics and time stepping: a system is "given X and t, write dX/dt".

#include <optional>
#include <string>
#include <string_view>

#include "a3/geometry.h"
#include "a3/state.h"

namespace a3 {

class MechanicalSystem;

class ParticleSystem {
 public:
  virtual ~ParticleSystem() = default;

  /// Short name of the system (the scene registry's key).
  virtual std::string_view name() const = 0;

  /// f(X, t): the derivative at the *given* state. Pure: it must not read or write the stored
  /// state (the trapezoidal rule and RK4 call it at states that are not the current one), and
  /// it keeps nothing of the evaluation in the system, so several threads may call it at once
  /// on one system, each with its own X and dXdt, and get the bits a lone call gets. A system
  /// that needs scratch memory takes the calling thread's own (see MechanicalSystem).
  virtual void evalF(const State& X, double t, State& dXdt) const = 0;

  /// Hard constraints that are not forces (pins, collisions): maps X at time t back onto the
  /// constraint set. Called after each full step of size h (h = 0: after no step), never
  /// inside a stepper's stages; start is the state the step began from, or empty when the
  /// caller has none (friction then corrects velocities only). Like evalF, safe on several
  /// threads at once with different X.
  virtual void project(State& /*X*/, const State& /*start*/, double /*t*/, double /*h*/) const {}

  /// Why X is not a sane state of this system (a3/divergence.h: a non-finite or huge entry; a
  /// mechanical system adds its effects' own checks, such as a torn spring), or nothing.
  virtual std::optional<std::string> findDivergence(const State& X) const;

  /// Total energy at X (kinetic + potential) or the system's own invariant; used by diagnostics.
  virtual double energy(const State& X, double t) const = 0;

  /// Number of particles shown (and written to CSV).
  virtual int particleCount() const = 0;

  /// Positions of the particles at X, one column each.
  virtual Eigen::Matrix3Xd particlePositions(const State& X) const = 0;

  /// What to draw for state X.
  virtual void geometry(const State& X, Geometry& out) const = 0;

  /// Texture coordinates of the particles that form a surface (the cloth's grid, in [0, 1]²),
  /// one column each; no columns when the system has no such surface.
  virtual Eigen::Matrix2Xd surfaceCoordinates() const { return Eigen::Matrix2Xd(2, 0); }
  /// The exact positions of the particles at time t from the initial state, for a system
  /// whose solution is known in closed form (the simple system); else nothing.
  virtual std::optional<Eigen::Matrix3Xd> exactPositions(double /*t*/) const {
    return std::nullopt;
  }
  /// The system as a MechanicalSystem (masses, forces, effects), or nullptr if it is not one.
  virtual MechanicalSystem* mechanical() { return nullptr; }
  virtual const MechanicalSystem* mechanical() const { return nullptr; }

  const State& state() const { return state_; }
  double time() const { return time_; }
  void setState(const State& X, double t) {
    state_ = X;
    time_ = t;
  }
  /// Makes X the state at t without copying it (O(1), no allocation) and leaves the previous
  /// state in X: a stepper hands over its result buffer and gets the old state back as
  /// scratch. On large systems the copy would be a pass over memory as long as a step's others.
  void exchangeState(State& X, double t) {
    state_.swap(X);
    time_ = t;
  }

  /// Applies project() to the stored state, after a step of size h (0: after none) whose
  /// starting state is not known.
  void projectState(double h = 0.0) { project(state_, State(), time_, h); }
  /// Applies project() to the stored state after a step of size h that began at start.
  void projectStep(const State& start, double h) { project(state_, start, time_, h); }

  /// Back to the initial state (the `r` key).
  virtual void reset() { setState(initialState_, initialTime_); }

 protected:
  /// Builders call this once the system is complete.
  void setInitialState(const State& X0, double t0 = 0.0) {
    initialState_ = X0;
    initialTime_ = t0;
    setState(X0, t0);
  }

 private:
  State state_;
  double time_ = 0.0;
  State initialState_;
  double initialTime_ = 0.0;
};

}  // namespace a3
