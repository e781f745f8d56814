#pragma once

#include "a3/effect.h"

namespace a3 {

/// Viscous drag on every particle: F_i = -k v_i.
class ViscousDrag final : public Effect {
 public:
  explicit ViscousDrag(double k) : k_(k) {}
  std::string_view name() const override { return "drag"; }
  void addForces(ConstPoints x, ConstPoints v, double t, Points f) const override;
  bool splitsByParticle() const override { return true; }
  void addRangeForces(ConstPoints x, ConstPoints v, double t, Points f, int begin,
                      int end) const override;
  /// ∂F_i/∂v_i = -k I
  void addJacobians(ConstPoints x, ConstPoints v, double t, ForceJacobian& J) const override;
  bool splitsJacobiansByParticle() const override { return true; }
  /// The diagonal blocks of [begin, end).
  void addRangeJacobians(ConstPoints x, ConstPoints v, double t, ForceJacobian& J, int begin,
                         int end) const override;
  double coefficient() const { return k_; }

 private:
  double k_;
};

}  // namespace a3
