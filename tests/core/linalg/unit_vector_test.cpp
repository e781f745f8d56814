// A direction at any scale: v / |v| without |v|² overflowing or underflowing.

#include "linalg/unit_vector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace a3 {
namespace {

TEST(UnitVector, IsTheSameDirectionAtEveryScale) {
  const Eigen::Vector3d v(3.0, -4.0, 12.0);  // |v| = 13
  const Eigen::Vector3d unit = v / 13.0;
  for (double scale : {1.0, 1e300, 1e-300, 1e-320, std::numeric_limits<double>::max() / 16}) {
    const Eigen::Vector3d u = unitVector(scale * v);
    EXPECT_NEAR((u - unit).norm(), 0.0, 1e-15) << scale;
  }
  // |v|² alone would be 0 or infinite here.
  EXPECT_EQ((1e-200 * v).norm(), 0.0);
  EXPECT_TRUE(std::isinf((1e200 * v).norm()));
  // The smallest subnormal: a direction all the same.
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(unitVector(Eigen::Vector3d(0, tiny, 0)), Eigen::Vector3d::UnitY());
}

TEST(UnitVector, ZeroAndNonFiniteVectorsHaveNoDirection) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v :
       {Eigen::Vector3d::Zero().eval(), Eigen::Vector3d(inf, 0, 0), Eigen::Vector3d(NAN, 1, 0)}) {
    EXPECT_FALSE(hasDirection(v)) << v.transpose();
    EXPECT_EQ(unitVector(v), Eigen::Vector3d::Zero()) << v.transpose();
  }
  EXPECT_TRUE(hasDirection(Eigen::Vector3d(0, 0, -1e-310)));
}

}  // namespace
}  // namespace a3
