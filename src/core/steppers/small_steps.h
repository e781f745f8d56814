#pragma once

#include <cstdint>
#include <vector>

#include "a3/bilateral_constraint.h"
#include "a3/time_stepper.h"
#include "constraints/distance_projector.h"

namespace a3 {

class Effect;
class MechanicalSystem;
class Projection;

/// XPBD in small steps (Macklin et al. 2016; "Small Steps in Physics Simulation", Macklin et
/// al. 2019): a step of h is `substeps` substeps of h_s = h / substeps, each
///   v += h_s M⁻¹ F(x, v, t),  x₀ = x,  x += h_s v,  pins to their path at t + h_s,
///   the rigid rows' carried multipliers applied (kWarmStart, DistanceProjector::begin),
///   `iterations` sweeps of the rows (constraints/distance_projector.h) and of the rigid
///   constraints (Δλ = -C / Σ w |∇C|²),  v = (x - x₀) / h_s,  then the colliders on x and v.
/// The rows are what the effects and projections give (Effect::distanceRows: springs as rows
/// of compliance 1/k; Projection::distanceRows: the strain limit and its tethers, unilateral
/// and rigid); F is the force of every other effect (gravity, drag, wind, the mouse); the
/// colliders are the projections that give no rows (floor, sphere, self-collision), run at the
/// end of every substep as other solvers run them after a step. Every projection still runs
/// after the step, as for every stepper. A spring row converges to the
/// spring's force as h_s -> 0 (α̃ = α/h_s² dominates), so the method is consistent, of order 1.
/// Works only on a MechanicalSystem; takeStep throws std::invalid_argument on any other.
class SmallSteps final : public TimeStepper {
 public:
  void configure(const StepperOptions& options) override;
  void takeStep(ParticleSystem& system, double h) override;
  int order() const override { return 1; }
  std::string_view name() const override { return "XPBD"; }

  int substeps() const { return substeps_; }
  int iterations() const { return iterations_; }
  /// The rows it projects (built on the first step of a system).
  const DistanceProjector& rows() const { return rows_; }

  static constexpr int kDefaultSubsteps = 20;
  /// The share of a rigid row's multiplier carried into the next substep.
  /// One sweep a substep from λ = 0 leaves a row that carries a steady force F beyond its
  /// length by about F h² (w_i + w_j), and the cloth's weight reaches its pins through rows
  /// that carry it all: carried over, the sweep corrects only what changed. Measured on the
  /// default cloth at 20 substeps (docs/cloth-models.md): the largest strain before the
  /// projections falls with the share up to 0.75, and the whole multiplier diverges at
  /// 128 x 128.
  static constexpr double kWarmStart = 0.75;

 private:
  /// Collects the rows and the effects that remain forces, for this system's structure.
  void gather(const MechanicalSystem& system);
  /// One substep of length hs from time t.
  void substep(const MechanicalSystem& system, Points x, Points v, double t, double hs);
  /// A sweep of the rigid constraints' rows (Gauss-Seidel, one constraint at a time).
  void projectRigid(const MechanicalSystem& system, Points x, ConstPoints v);

  int substeps_ = kDefaultSubsteps;
  int iterations_ = 1;
  DistanceProjector rows_;
  std::vector<const Effect*> forces_;         ///< the effects that give no rows
  std::vector<const Projection*> colliders_;  ///< the projections that give no rows
  std::vector<ConstraintRow> rigidRows_;
  std::uint64_t systemId_ = 0;
  unsigned version_ = 0;
  State next_;
  Eigen::Matrix3Xd f_, x0_;
};

}  // namespace a3
