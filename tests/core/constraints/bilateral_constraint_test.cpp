// Every rigid constraint type: J = ∂C/∂x against central differences of C, J̇ q̇ against the
// time derivative of J q̇ along a curved path, and the input each one refuses.

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

#include "a3/mechanical_system.h"
#include "constraints/circle_constraint.h"
#include "constraints/line_constraint.h"
#include "constraints/plane_constraint.h"
#include "constraints/rigid_constraints.h"
#include "constraints/rod_constraint.h"

namespace a3 {
namespace {

constexpr int kParticles = 4;

struct Case {
  const char* label;
  std::function<std::unique_ptr<BilateralConstraint>()> make;
};

std::vector<Case> cases() {
  return {
      {"rod", [] { return std::make_unique<RodConstraint>(2, 0, 0.9); }},
      {"rod_to_point",
       [] { return std::make_unique<RodConstraint>(1, Eigen::Vector3d(0.4, -1.0, 2.0), 1.3); }},
      {"circle",
       [] {
         return std::make_unique<CircleConstraint>(3, Eigen::Vector3d(0.1, 0.7, -0.2), 0.8,
                                                   Eigen::Vector3d(1.0, 2.0, -0.5));
       }},
      {"plane",
       [] {
         return std::make_unique<PlaneConstraint>(0, Eigen::Vector3d(0.3, 0.2, 0.1),
                                                  Eigen::Vector3d(-1.0, 0.5, 2.0));
       }},
      {"line",
       [] {
         return std::make_unique<LineConstraint>(2, Eigen::Vector3d(-0.3, 0.9, 0.4),
                                                 Eigen::Vector3d(0.2, -1.0, 0.7));
       }},
  };
}

Eigen::Matrix3Xd randomPoints(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::Matrix3Xd x(3, kParticles);
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = u(rng);
  return x;
}

ConstPoints view(const Eigen::Matrix3Xd& x) { return ConstPoints(x.data(), 3, x.cols()); }

std::vector<ConstraintRow> rowsAt(const BilateralConstraint& c, const Eigen::Matrix3Xd& x,
                                  const Eigen::Matrix3Xd& v) {
  std::vector<ConstraintRow> rows(c.rows());
  c.evaluate(view(x), view(v), rows.data());
  return rows;
}

// Row k of J as a dense 3 × n matrix.
Eigen::Matrix3Xd dense(const ConstraintRow& r) {
  Eigen::Matrix3Xd J = Eigen::Matrix3Xd::Zero(3, kParticles);
  J.col(r.i) += r.gi;
  J.col(r.j) += r.gj;
  return J;
}

class ConstraintType : public ::testing::TestWithParam<Case> {};

TEST_P(ConstraintType, JacobianMatchesCentralDifferencesOfC) {
  const auto c = GetParam().make();
  std::mt19937 rng(17);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Matrix3Xd x = randomPoints(rng, 1.5), v = randomPoints(rng, 1.0);
    const std::vector<ConstraintRow> rows = rowsAt(*c, x, v);
    const double d = 1e-6;
    for (int k = 0; k < c->rows(); ++k) {
      const Eigen::Matrix3Xd J = dense(rows[k]);
      Eigen::Matrix3Xd numeric(3, kParticles);
      for (int p = 0; p < kParticles; ++p)
        for (int a = 0; a < 3; ++a) {
          // ∂C/∂x_pa ≈ (C(x + d e) - C(x - d e)) / (2d), error O(d²)
          Eigen::Matrix3Xd plus = x, minus = x;
          plus(a, p) += d;
          minus(a, p) -= d;
          numeric(a, p) = (rowsAt(*c, plus, v)[k].c - rowsAt(*c, minus, v)[k].c) / (2 * d);
        }
      EXPECT_LT((J - numeric).cwiseAbs().maxCoeff(), 1e-8) << "row " << k << "\nJ =\n"
                                                           << J << "\ncentral differences =\n"
                                                           << numeric;
      // Ċ = J q̇, as the row computes it.
      EXPECT_NEAR(rows[k].rate(view(v)), (J.array() * v.array()).sum(), 1e-12);
    }
  }
}

TEST_P(ConstraintType, JdotQdotIsTheTimeDerivativeOfJQdotAlongACurvedPath) {
  // x(t) = x₀ + v₀ t + ½ a t², q̇ = v₀ + a t: d/dt (J q̇) = J̇ q̇ + J q̈, so J̇ q̇ = d/dt (J q̇) - J a.
  const auto c = GetParam().make();
  std::mt19937 rng(29);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Matrix3Xd x0 = randomPoints(rng, 1.5), v0 = randomPoints(rng, 1.0),
                           a = randomPoints(rng, 2.0);
    const double t = 0.3, d = 1e-5;
    auto path = [&](double s, Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& v) {
      x = x0 + v0 * s + 0.5 * a * s * s;
      v = v0 + a * s;
    };
    Eigen::Matrix3Xd x, v, xp, vp, xm, vm;
    path(t, x, v);
    path(t + d, xp, vp);
    path(t - d, xm, vm);
    const std::vector<ConstraintRow> at = rowsAt(*c, x, v), plus = rowsAt(*c, xp, vp),
                                     minus = rowsAt(*c, xm, vm);
    for (int k = 0; k < c->rows(); ++k) {
      const double ddt = (plus[k].rate(view(vp)) - minus[k].rate(view(vm))) / (2 * d);
      const double ja = (dense(at[k]).array() * a.array()).sum();
      EXPECT_NEAR(at[k].jdotv, ddt - ja, 1e-7 * (1 + std::abs(ddt))) << "row " << k;
    }
  }
}

TEST_P(ConstraintType, ANamedParticleBeyondTheSystemIsRefused) {
  // One particle too few: the last one it names is missing.
  auto c = GetParam().make();
  const int n = c->lastParticle();
  MechanicalSystem s("few");
  for (int k = 0; k < n; ++k) s.addParticle(Eigen::Vector3d(k, 0, 0), 1.0);
  try {
    s.addRigidConstraint(std::move(c));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the system has " + std::to_string(n) + " particles"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(s.rigidConstraints().empty());
}

INSTANTIATE_TEST_SUITE_P(EveryType, ConstraintType, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(RodConstraint, IsALengthToFirstOrder) {
  // C = (|d|² - L²)/(2L) = (|d| - L)(|d| + L)/(2L) ≈ |d| - L near the rod's length.
  const RodConstraint rod(0, 1, 2.0);
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 2);
  x(0, 1) = 2.0 + 1e-6;
  ConstraintRow r;
  rod.evaluate(view(x), view(x), &r);
  EXPECT_NEAR(r.c, 1e-6, 1e-12);  // |d| = 2 + 1e-6
}

TEST(BilateralConstraints, RefuseBadInput) {
  const Eigen::Vector3d p(0, 0, 0), n(0, 1, 0);
  auto refuses = [](auto make, const char* what) {
    try {
      make();
      ADD_FAILURE() << "accepted " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  };
  refuses([] { RodConstraint(0, 0, 1.0); }, "a rod from a particle to itself");
  refuses([] { RodConstraint(-1, 2, 1.0); }, "a negative index");
  refuses([] { RodConstraint(0, 1, 0.0); }, "a rod of length 0");
  refuses([] { RodConstraint(0, 1, -2.0); }, "a negative length");
  refuses([] { RodConstraint(0, 1, std::nan("")); }, "a NaN length");
  refuses([&] { RodConstraint(0, Eigen::Vector3d(0, std::nan(""), 0), 1.0); }, "a NaN point");
  refuses([&] { CircleConstraint(0, p, 0.0, n); }, "a circle of radius 0");
  refuses([&] { CircleConstraint(0, p, 1.0, Eigen::Vector3d::Zero()); }, "a zero normal");
  refuses([&] { CircleConstraint(0, p, INFINITY, n); }, "an infinite radius");
  refuses([&] { PlaneConstraint(0, p, Eigen::Vector3d::Zero()); }, "a plane without normal");
  refuses([&] { LineConstraint(0, p, Eigen::Vector3d::Zero()); }, "a line without direction");
}

}  // namespace
}  // namespace a3
