#pragma once
// Provot's (1995) deformation constraint: no spring stretches beyond (1 + max) times its rest
// length, a projection after each step like the pins and the colliders.

#include <vector>

#include "a3/constraint.h"
#include "a3/spring_kind.h"

namespace a3 {

class Springs;

struct StrainLimitParams {
  double max = 0.05;        ///< the largest stretch allowed, (|d| - r) / r
  int iterations = 32;      ///< sweeps over the springs at most per step
  bool shear = true;        ///< limit the shear springs as well as the structural ones
  double tolerance = 1e-3;  ///< sweeps stop when no spring is beyond (1 + tolerance) its limit
};

/// After each step, every limited spring with |d| > (1 + max) r is shortened back to (1 + max) r
/// by moving its ends along d, in proportion to their inverse masses (pinned ends, of inverse
/// mass 0, never move; the momentum is kept). Jacobi sweeps (see strain_limit.cpp) repeat until
/// no spring is beyond the limit (to `tolerance` of it) or the sweeps run out; violation()
/// tells how far beyond the worst one still is. The velocities then follow the positions: each
/// particle's v gains Δx / h, its total correction over the step's length, as Provot does, so that
/// a correction is not undone by the velocity that caused it. Projections may run at once on
/// any threads: the sweeps' scratch is the calling thread's own (no allocation once it has
/// grown to the system).
class StrainLimit final : public Constraint {
 public:
  /// Limits the structural (and shear) springs of `springs`; inverseMasses as the system's.
  StrainLimit(const Springs& springs, const Eigen::VectorXd& inverseMasses,
              const StrainLimitParams& p);
  std::string_view name() const override { return "strain limit"; }
  void project(Points x, Points v, ConstPoints start, double t, double h) const override;
  /// The largest stretch beyond the limit, max(0, (|d| - r)/r - max), over the limited springs.
  double violation(ConstPoints x) const override;
  /// The largest stretch (|d| - r)/r of a limited spring.
  double maxStrain(ConstPoints x) const;
  const StrainLimitParams& params() const { return p_; }
  int size() const { return static_cast<int>(i_.size()); }

 private:
  StrainLimitParams p_;
  std::vector<int> i_, j_;
  std::vector<double> limit_;   ///< (1 + max) r of each limited spring
  std::vector<double> limit2_;  ///< its square
  std::vector<double> rest_;
  std::vector<double> wi_, wj_;  ///< the ends' shares w_i / (w_i + w_j), w_j / (w_i + w_j)
};

}  // namespace a3
