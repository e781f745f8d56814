// The stable steps the built-in scenes quote (SceneSpec::stableSteps, from make stability) are
// true: at 0.8 times the quoted step each solver keeps its scene, at 1.5 times it loses it.
// Lost means the divergence check fires or a structural or shear spring (or a triangle, along u
// or v) stretches beyond twice its rest length, the criterion the measurement used; the cloth
// swings from t = 2 s to 10 s.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "a3/mechanical_system.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "forces/springs.h"
#include "forces/triangle_stretch_shear.h"
#include "projections/self_collision.h"
#include "scene/scene_registry.h"

namespace a3 {
namespace {

struct Limit {
  std::string scene;
  char solver;
  double h;
  friend void PrintTo(const Limit& l, std::ostream* os) {
    *os << l.scene << " " << l.solver << " " << l.h;
  }
};

std::vector<Limit> quotedLimits() {
  std::vector<Limit> out;
  for (const SceneInfo& s : scenes())
    for (const auto& [solver, h] : s.spec(SceneOptions{}).stableSteps)
      out.push_back({std::string(s.name), solver, h});
  return out;
}

/// The largest stretch of a structural or shear spring, or of a triangle along u or v (0
/// without either: a system of rods is lost when the divergence check finds a rod broken).
double worstStretch(const MechanicalSystem& sys) {
  const Springs* s = sys.find<Springs>();
  const ConstPoints x = positions(sys.state());
  double worst = 0;
  if (!s) {  // a cloth of triangles: their strain along u and v
    const TriangleStretchShear* t = sys.find<TriangleStretchShear>();
    if (!t) return 0.0;
    for (int k = 0; k < t->size(); ++k) {
      const Eigen::Vector3d strain = t->strains(x, k);
      worst = std::max({worst, strain[0], strain[1]});
    }
    return worst;
  }
  for (int q = 0; q < s->size(); ++q)
    if (s->kind(q) != SpringKind::kFlex)
      worst =
          std::max(worst, (x.col(s->first(q)) - x.col(s->second(q))).norm() / s->restLength(q) - 1);
  return worst;
}

/// Whether `solver` at step h keeps the scene for `duration` seconds (swinging from 2 to 10 s).
bool keeps(const Limit& l, double h, double duration) {
  const SceneInfo* info = findScene(l.scene);
  Scene scene = info->make(SceneOptions{});
  auto& sys = dynamic_cast<MechanicalSystem&>(*scene.system);
  Simulation sim(std::move(scene.system), findStepper(l.solver)->make(), h);
  const long steps = std::lround(std::ceil(duration / h));
  for (long k = 0; k < steps; ++k) {
    if (k == std::lround(2.0 / h) || k == std::lround(10.0 / h)) sys.swing().toggle(sys.time());
    if (!sim.step()) return false;
    if (k % 16 == 0 && worstStretch(sys) > 1.0) return false;
  }
  std::printf("%s, %c at h = %g: largest energy excess %.3g S\n", l.scene.c_str(), l.solver, h,
              sim.largestEnergyExcess());
  return worstStretch(sys) <= 1.0;
}

class QuotedStableStep : public ::testing::TestWithParam<Limit> {};

TEST_P(QuotedStableStep, HoldsBelowAndFailsAbove) {
  const Limit& l = GetParam();
  // The stiff cloth's limits were measured over 2 s (its fast modes explode within a
  // fraction of that), the default cloth's over 10 s with the swing, the scenes with rigid
  // constraints (make stability's second table) over its 20 s.
  const bool rigid = findScene(l.scene)->spec(SceneOptions{}).hasRigidConstraints();
  const double duration = l.scene == "stiff-cloth" ? 2.0 : rigid ? 20.0 : 10.0;
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  if (l.h < 1e-4) GTEST_SKIP() << "a million steps: optimized, unsanitized builds only";
  // The triangle cloth's limits (tens of thousands of steps of its serial effects).
  if (duration / (0.8 * l.h) > 20000)
    GTEST_SKIP() << "over 20,000 steps: optimized, unsanitized builds only";
  // The rope's 20 s runs (a constraint solve in every evaluation).
  if (rigid) GTEST_SKIP() << "20 s of rigid constraints: optimized, unsanitized builds only";
  // The heap's 10 s runs (a self-collision projection after every step).
  if (findScene(l.scene)->spec(SceneOptions{}).find<SelfCollisionParams>())
    GTEST_SKIP() << "10 s of self-collision: optimized, unsanitized builds only";
#endif
  EXPECT_TRUE(keeps(l, 0.8 * l.h, duration)) << "unstable below the quoted step";
  EXPECT_FALSE(keeps(l, 1.5 * l.h, duration)) << "still stable well above the quoted step";
}

INSTANTIATE_TEST_SUITE_P(EveryScene, QuotedStableStep, ::testing::ValuesIn(quotedLimits()),
                         [](const auto& info) {
                           std::string name = info.param.scene + "_" + info.param.solver;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace a3
