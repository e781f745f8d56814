#pragma once

#include "a3/mechanical_system.h"

namespace a3 {

struct SystemType;

struct JellyParams {
  int a = 5, b = 5, c = 5;  ///< particles along x, y and z (each >= 2)
  double spacing = 0.25;
  double mass = 0.02;  ///< per particle
  // Soft, damped springs: the explicit solvers keep it at the steps a person types (the
  // trapezoidal rule and RK4 at h = 0.01 to 0.03, forward Euler at 0.001).
  double kStructural = 20.0;
  double kShear = 10.0;
  double kFlex = 5.0;
  double damping = 0.005;  ///< a damper along each spring with c = damping × k (seconds)
  double restLengthScale = 1.0;
  double drag = 0.01;
  double gravity = 9.8;
  Eigen::Vector3d origin = Eigen::Vector3d(-0.5, 1.0, -0.5);  ///< corner with the least x, y, z
};

/// The assignment's "wobbly gelatin": an a×b×c lattice of particles with springs in three
/// dimensions.
///   structural (axis neighbours):   (a-1)bc + a(b-1)c + ab(c-1)
///   shear (face and body diagonals): 2[(a-1)(b-1)c + (a-1)b(c-1) + a(b-1)(c-1)]
///                                    + 4(a-1)(b-1)(c-1)
///   flex (every second particle):    (a-2)bc + a(b-2)c + ab(c-2)
/// Its six faces form an outward-facing triangle surface for drawing and wind.
class JellySystem final : public MechanicalSystem {
 public:
  explicit JellySystem(const JellyParams& p = {});
  int indexOf(int i, int j, int k) const { return (i * params_.b + j) * params_.c + k; }
  const JellyParams& params() const { return params_; }

  static int structuralCount(int a, int b, int c);
  static int shearCount(int a, int b, int c);
  static int flexCount(int a, int b, int c);

 private:
  JellyParams params_;
};

/// The jelly as scene files spell it ("system": {"type": ...}).
const SystemType& jellySystemType();

}  // namespace a3
