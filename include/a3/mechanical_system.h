#pragma once
// A second-order system of particles: masses, a list of effects, pins, constraints.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "a3/bilateral_constraint.h"
#include "a3/effect.h"
#include "a3/particle_system.h"
#include "a3/projection.h"
#include "a3/swing.h"

namespace a3 {

class Springs;
class ForceJacobian;
class RigidConstraints;

/// A particle held at its anchor (plus the swing's offset when it is on).
struct Pin {
  int particle = 0;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
};

/// The narrower interface that steppers needing more than evalF ask for (implicit Euler needs
/// forces and their Jacobians, symplectic steppers the x/v split). State layout:
/// X = [x_0 … x_{n-1} | v_0 … v_{n-1}].
class MechanicalSystem : public ParticleSystem {
 public:
  explicit MechanicalSystem(std::string name);
  MechanicalSystem(MechanicalSystem&&) noexcept;
  MechanicalSystem& operator=(MechanicalSystem&&) noexcept;
  ~MechanicalSystem() override;

  std::string_view name() const override { return name_; }
  /// Names the system after the scene that built it ("drape" rather than "cloth").
  void rename(std::string name) { name_ = std::move(name); }

  // --- building (before finalize) ---
  int addParticle(const Eigen::Vector3d& x, double mass,
                  const Eigen::Vector3d& v = Eigen::Vector3d::Zero());
  /// Holds particle i at its current position: inverse mass 0 and a prescribed trajectory.
  void pin(int i);
  /// Adds an effect; the system owns it.
  template <class E>
  E& addEffect(std::unique_ptr<E> effect) {
    E& ref = *effect;
    effects_.push_back(std::move(effect));
    ++structureVersion_;
    return ref;
  }
  const Eigen::Vector3d& initialPosition(int i) const { return x0_[i]; }
  /// Adds a collider or other after-step projection (a3/projection.h); the system owns it.
  template <class P>
  P& addProjection(std::unique_ptr<P> projection) {
    P& ref = *projection;
    projections_.push_back(std::move(projection));
    return ref;
  }
  const std::vector<std::unique_ptr<Projection>>& projections() const { return projections_; }
  /// The first projection of type P, or nullptr (mutable: the arrow keys move the sphere).
  template <class P>
  P* findProjection() {
    for (const auto& c : projections_)
      if (auto* p = dynamic_cast<P*>(c.get())) return p;
    return nullptr;
  }
  /// Adds a rigid constraint C(x) = 0 (a rod, a bead's wire), held by the force evalF adds
  /// after every effect and the pins (constraints/rigid_constraints.h); the system owns it. Throws
  /// std::invalid_argument if it names a particle the system lacks.
  template <class C>
  C& addRigidConstraint(std::unique_ptr<C> constraint) {
    C& ref = *constraint;
    addRigid(std::move(constraint));
    return ref;
  }
  /// The rigid constraints, their feedback terms, solver settings and statistics.
  RigidConstraints& rigidConstraints() { return *rigid_; }
  const RigidConstraints& rigidConstraints() const { return *rigid_; }
  /// Removes (and destroys) an effect at run time, e.g. the mouse-drag spring; false if absent.
  bool removeEffect(const Effect* effect);
  /// Changes whenever the list of effects changes: steppers that cache a sparsity pattern
  /// rebuild it when this differs from the value they saw.
  unsigned structureVersion() const { return structureVersion_; }
  /// A number no other MechanicalSystem of this process has had; a move gives both systems new
  /// ones. With structureVersion it names the structure a stepper's cache was built for: an
  /// address can be reused by another system, this cannot.
  std::uint64_t id() const { return id_.value(); }
  /// The triangles over the particles that form a surface (the cloth), for drawing and wind.
  void setSurface(std::vector<Eigen::Vector3i> triangles) { triangles_ = std::move(triangles); }
  const std::vector<Eigen::Vector3i>& surface() const { return triangles_; }
  /// Makes the initial state from the particles added so far.
  void finalize();

  // --- the mechanical interface ---
  int particleCount() const override { return static_cast<int>(mass_.size()); }
  const Eigen::VectorXd& masses() const { return mass_; }
  /// 1/m for free particles, 0 for pinned ones.
  const Eigen::VectorXd& inverseMasses() const { return inverseMass_; }
  const std::vector<Pin>& pins() const { return pins_; }
  /// The prescribed position of pin k at time t: its anchor plus the swing's offset (its
  /// velocity and acceleration are pinMotion(t).v and .a, the same for every pin).
  Eigen::Vector3d pinPosition(int k, double t) const;
  PinOffset pinMotion(double t) const { return swing_.at(t); }

  /// F(x, v, t): the sum of every effect's force. Effects that evaluate by particle range
  /// (effect.h) come first, the particles split over threads when threadCount() allows it and
  /// there are enough of them (a3/parallel.h); the result is the same, bit for bit, for any
  /// thread count. Like evalF, it may run on several threads at once.
  void forces(ConstPoints x, ConstPoints v, double t, Points f) const;
  /// Adds every effect's ∂F/∂x and ∂F/∂v at (x, v, t) to J (effects without one add nothing).
  void addForceJacobians(ConstPoints x, ConstPoints v, double t, ForceJacobian& J) const;
  /// forces(x, v, t, f) and addForceJacobians(x, v, t, J) at once (the same f, bit for bit, and
  /// the same J up to the order of its sums): the effects that do not split give both in one
  /// pass (Effect::addForcesAndJacobians), then those that split add their Jacobians: by rows
  /// over the threads, in J's combined form, when each has the range form
  /// (Effect::addRangeJacobians; the same J, bit for bit, on any thread count).
  void forcesAndJacobians(ConstPoints x, ConstPoints v, double t, Points f, ForceJacobian& J) const;

  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  /// The first effect of type E, or nullptr.
  template <class E>
  const E* find() const {
    for (const auto& e : effects_)
      if (auto* p = dynamic_cast<const E*>(e.get())) return p;
    return nullptr;
  }

  Swing& swing() { return swing_; }
  const Swing& swing() const { return swing_; }

  // --- ParticleSystem ---
  /// dx/dt = v, dv/dt = M⁻¹ F(x, v, t); pinned particles follow their prescribed trajectory;
  /// then the rigid constraints' force, if there are any.
  void evalF(const State& X, double t, State& dXdt) const override;
  /// Applies the constraints (colliders), then puts pinned particles exactly on their
  /// trajectory.
  void project(State& X, const State& start, double t, double h) const override;
  /// The state's entries, then every effect's own check, then the rigid constraints'.
  std::optional<std::string> findDivergence(const State& X) const override;
  /// ½ Σ m v² + Σ effects' potential energies (pinned particles' kinetic energy excluded).
  double energy(const State& X, double t) const override;
  /// ½ Σ m v² over the free particles.
  double kineticEnergy(const State& X) const;
  /// Σ of the effects' potential energies at positions x.
  double potentialEnergy(ConstPoints x, double t) const;
  Eigen::Matrix3Xd particlePositions(const State& X) const override;
  void geometry(const State& X, Geometry& out) const override;
  void reset() override;
  MechanicalSystem* mechanical() override { return this; }
  const MechanicalSystem* mechanical() const override { return this; }

 private:
  /// f = F(x, v, t) (forces); with dxdt, evalF but the pins in the same passes over the
  /// particles: dxdt = v and f = M⁻¹F; with J, forcesAndJacobians.
  void evaluate(ConstPoints x, ConstPoints v, double t, Points f, double* dxdt,
                ForceJacobian* J = nullptr) const;
  void addRigid(std::unique_ptr<BilateralConstraint> constraint);

  /// Drawn from a process-wide counter on construction, and for both sides of a move.
  class Id {
   public:
    Id() : value_(next()) {}
    Id(Id&& other) noexcept : Id() { other.value_ = next(); }
    Id& operator=(Id&& other) noexcept {
      value_ = next();
      other.value_ = next();
      return *this;
    }
    std::uint64_t value() const { return value_; }

   private:
    static std::uint64_t next();
    std::uint64_t value_;
  };

  Id id_;
  std::string name_;
  std::vector<Eigen::Vector3d> x0_, v0_;
  Eigen::VectorXd mass_, inverseMass_;
  std::vector<Pin> pins_;
  std::vector<std::unique_ptr<Effect>> effects_;
  std::vector<std::unique_ptr<Projection>> projections_;
  /// Held by pointer, so that this header shows none of their parts.
  std::unique_ptr<RigidConstraints> rigid_;
  std::vector<Eigen::Vector3i> triangles_;
  Swing swing_;
  unsigned structureVersion_ = 0;
};

}  // namespace a3
