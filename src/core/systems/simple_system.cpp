#include "systems/simple_system.h"

#include <cmath>

#include "a3/system_type.h"

namespace a3 {

SimpleSystem::SimpleSystem(const Eigen::Vector3d& start) : start_(start) {
  setInitialState(start_, 0.0);
}

void SimpleSystem::evalF(const State& X, double, State& dXdt) const {
  // f(X) = (-y, x, 0)
  if (dXdt.size() != 3) dXdt.resize(3);
  dXdt << -X[1], X[0], 0.0;
}

double SimpleSystem::energy(const State& X, double) const {
  return 0.5 * (X[0] * X[0] + X[1] * X[1]);
}

Eigen::Matrix3Xd SimpleSystem::particlePositions(const State& X) const { return X.head<3>(); }

void SimpleSystem::geometry(const State& X, Geometry& out) const {
  out.points = X.head<3>();
  out.pinned.assign(1, false);
  out.segments.clear();
  out.guides.clear();
  out.anchors.clear();
  out.triangles.clear();
  out.normals.resize(3, 0);
}

Eigen::Vector3d SimpleSystem::exact(double t) const {
  // Rotation of the start point about z by the angle t.
  const double c = std::cos(t), s = std::sin(t);
  return {c * start_.x() - s * start_.y(), s * start_.x() + c * start_.y(), start_.z()};
}

const SystemType& simpleSystemType() {
  static const SystemType type{
      "simple",
      "one particle circling the origin (first order)",
      typeid(SimpleParams),
      [] { return std::any(SimpleParams{}); },
      [](SceneFields& f, std::any& a) { f.point("start", paramsOf<SimpleParams>(a).start); },
      [](std::any&) { return std::vector<SystemEffect>{}; },
      [](const std::any& a) -> std::unique_ptr<ParticleSystem> {
        return std::make_unique<SimpleSystem>(paramsOf<SimpleParams>(a).start);
      },
      [](const std::any&) { return 1L; },
      false,
      false,
  };
  return type;
}

}  // namespace a3
