// Wind: the force law against a hand computation, reproducibility, and the `d` toggle.

#include "forces/wind.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "a3/mechanical_system.h"
#include "a3/simulation.h"
#include "a3/stepper_registry.h"
#include "scene/scene_builder.h"
#include "scene/scene_registry.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

Eigen::Matrix3Xd windForces(const Wind& wind, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                            double t) {
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  wind.addForces(ConstPoints(x.data(), 3, x.cols()), ConstPoints(v.data(), 3, v.cols()), t,
                 Points(f.data(), 3, f.cols()));
  return f;
}

TEST(Wind, TriangleForceIsNormalComponentTimesArea) {
  WindParams p;
  p.direction = Eigen::Vector3d(0, 0, 1);
  p.speed = 2.0;
  p.gust = 0.0;  // steady: w = (0, 0, 2)
  p.coefficient = 0.5;
  p.friction = 0.1;
  // A right triangle of legs 1 and 2 in the x–y plane: area 1, normal ±z.
  Eigen::Matrix3Xd x(3, 3);
  x << 0, 1, 0,  //
      0, 0, 2,   //
      0, 0, 0;
  Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, 3);
  v(2, 0) = 0.6;  // mean velocity (0, 0, 0.2): the air moves 1.8 faster than the triangle
  const Wind wind(p, {Eigen::Vector3i(0, 1, 2)});
  const Eigen::Matrix3Xd f = windForces(wind, x, v, 0.7);
  // F = c ((w - v̄)·n) n A = 0.5 · 1.8 · 1 along z, a third on each vertex.
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(f(2, k), 0.5 * 1.8 / 3, 1e-15);
    EXPECT_EQ(f(0, k), 0.0);
    EXPECT_EQ(f(1, k), 0.0);
  }
  // Edge-on to the wind (w = (2, 0, 0) in the triangle's plane): no pressure, only skin
  // friction along the wind, c_t |w| A = 0.1 · 2 · 1.
  p.direction = Eigen::Vector3d(1, 0, 0);
  const Eigen::Matrix3Xd g =
      windForces(Wind(p, {Eigen::Vector3i(0, 1, 2)}), x, Eigen::Matrix3Xd::Zero(3, 3), 0.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(g(0, k), 0.1 * 2.0 / 3, 1e-15);
    EXPECT_NEAR(g(1, k), 0.0, 1e-15);
    EXPECT_NEAR(g(2, k), 0.0, 1e-15);
  }
}

TEST(Wind, ParticleForceWithoutASurface) {
  WindParams p;
  p.direction = Eigen::Vector3d(1, 0, 0);
  p.speed = 3.0;
  p.gust = 0.0;
  p.coefficient = 0.2;
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 2), v = Eigen::Matrix3Xd::Zero(3, 2);
  v(0, 1) = 1.0;
  const Eigen::Matrix3Xd f = windForces(Wind(p, {}), x, v, 0.0);
  EXPECT_NEAR(f(0, 0), 0.2 * 3.0, 1e-15);  // F = c (w - v)
  EXPECT_NEAR(f(0, 1), 0.2 * 2.0, 1e-15);
}

TEST(Wind, SameSeedSameBreezeOtherSeedOtherBreezeSmoothInTime) {
  WindParams p;
  const Wind a(p, {}), b(p, {});
  p.seed = 2;
  const Wind c(p, {});
  double differ = 0.0;
  for (double t = 0; t < 10; t += 0.37) {
    EXPECT_EQ(a.velocity(t), b.velocity(t));
    differ = std::max(differ, (a.velocity(t) - c.velocity(t)).norm());
    // Smooth: |w'| is bounded by speed · gust · max ω (periods >= 1.5 s).
    const double h = 1e-4;
    const double rate = (a.velocity(t + h) - a.velocity(t)).norm() / h;
    EXPECT_LT(rate, p.speed * p.gust * 6.2832 / 1.5 + 1e-6);
  }
  EXPECT_GT(differ, 0.1);
  // It does vary: gusts.
  EXPECT_GT((a.velocity(0.0) - a.velocity(2.0)).norm(), 1e-3);
}

TEST(Wind, ToggledOffItIsAbsentAndCostsNothing) {
  SceneOptions o;
  o.clothSize = 5;
  Scene scene = findScene("cloth")->make(o);
  const Scene plain = findScene("cloth")->make(o);
  auto& cloth = dynamic_cast<MechanicalSystem&>(*scene.system);
  EXPECT_FALSE(cloth.find<Wind>());
  EXPECT_TRUE(toggleWind(*scene.system, scene.spec));
  ASSERT_TRUE(cloth.find<Wind>());
  State windy, calm, without;
  cloth.evalF(cloth.state(), 0.5, windy);
  plain.system->evalF(plain.system->state(), 0.5, calm);
  EXPECT_NE(windy, calm);
  EXPECT_FALSE(toggleWind(*scene.system, scene.spec));
  EXPECT_FALSE(cloth.find<Wind>());
  EXPECT_EQ(cloth.effects().size(),
            dynamic_cast<const MechanicalSystem&>(*plain.system).effects().size());
  cloth.evalF(cloth.state(), 0.5, without);
  EXPECT_EQ(without, calm);
}

TEST(Wind, PushesTheFlagDownwind) {
  SceneOptions o;
  o.clothSize = 8;
  Scene windy = findScene("flag")->make(o);
  SceneSpec calmSpec = findScene("flag")->spec(o);
  calmSpec.effects.clear();  // the flag's only added effect is its wind
  Scene calm = buildScene(calmSpec);
  auto rk4 = findStepper('r')->make();
  for (int k = 0; k < 2000; ++k) {
    rk4->takeStep(*windy.system, 1e-3);
    rk4->takeStep(*calm.system, 1e-3);
  }
  // The wind blows towards +z (and +x): the free half of the flag moves that way.
  const double zWindy = positions(windy.system->state()).row(2).mean();
  const double zCalm = positions(calm.system->state()).row(2).mean();
  EXPECT_LT(std::abs(zCalm), 1e-9);  // in its plane, by symmetry
  EXPECT_GT(zWindy, 0.05);
}

// The flag of triangles under its own solver (implicit Euler at 1/60) flaps: between 5 s and
// 15 s its free lower corner swings downwind and back by more than a tenth of the flag's width,
// and on average the flag lies downwind (+z). Without the wind it hangs in its plane.
TEST(Wind, TheFlagOfTrianglesFlaps) {
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "two 15 s flags: optimized, unsanitized builds";
#endif
  for (bool windy : {true, false}) {
    SceneSpec spec = findScene("flag-bw")->spec({});
    if (!windy) spec.effects.clear();  // the flag's only added effect is its wind
    Scene flag = buildScene(spec);
    auto& cloth = dynamic_cast<ClothSystem&>(*flag.system);
    Simulation sim(std::move(flag.system), findStepper(flag.solver)->make(), flag.stepSize);
    const int corner = cloth.indexOf(cloth.n() - 1, cloth.n() - 1);
    double lowest = INFINITY, highest = -INFINITY, meanZ = 0;
    const long start = std::lround(5.0 / flag.stepSize), end = std::lround(15.0 / flag.stepSize);
    for (long k = 0; k < end; ++k) {
      ASSERT_TRUE(sim.step()) << *sim.divergence();
      if (k < start) continue;
      const double z = positions(cloth.state())(2, corner);
      lowest = std::min(lowest, z);
      highest = std::max(highest, z);
      meanZ += positions(cloth.state()).row(2).mean() / double(end - start);
    }
    if (windy) {
      EXPECT_GT(highest - lowest, 0.1 * cloth.params().width) << "it flaps";
      EXPECT_GT(meanZ, 0.05) << "downwind";
    } else {
      EXPECT_LT(std::max(std::abs(lowest), std::abs(highest)), 1e-9) << "in its plane";
    }
  }
}

}  // namespace
}  // namespace a3
