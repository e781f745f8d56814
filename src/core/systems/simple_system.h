#pragma once

#include "a3/particle_system.h"

namespace a3 {

struct SystemType;

struct SimpleParams {
  Eigen::Vector3d start = Eigen::Vector3d(1, 0, 0);
};

/// The assignment's first-order test system: one particle, f(X) = (-y, x, 0). The exact
/// solution rotates the start point about the z axis by the angle t.
class SimpleSystem final : public ParticleSystem {
 public:
  explicit SimpleSystem(const Eigen::Vector3d& start = Eigen::Vector3d(1, 0, 0));
  std::string_view name() const override { return "simple"; }
  void evalF(const State& X, double t, State& dXdt) const override;
  /// The invariant ½ (x² + y²), which the exact flow conserves.
  double energy(const State& X, double t) const override;
  int particleCount() const override { return 1; }
  Eigen::Matrix3Xd particlePositions(const State& X) const override;
  void geometry(const State& X, Geometry& out) const override;
  /// The exact solution at time t.
  Eigen::Vector3d exact(double t) const;
  std::optional<Eigen::Matrix3Xd> exactPositions(double t) const override {
    return Eigen::Matrix3Xd(exact(t));
  }

 private:
  Eigen::Vector3d start_;
};

/// The simple system as scene files spell it ("system": {"type": ...}).
const SystemType& simpleSystemType();

}  // namespace a3
