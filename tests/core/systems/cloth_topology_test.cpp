// The cloth's springs: counts by kind, no duplicates, rest length = initial length, one rest
// length per kind.

#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "forces/springs.h"
#include "systems/cloth_system.h"

namespace a3 {
namespace {

class ClothTopology : public ::testing::TestWithParam<int> {};

TEST_P(ClothTopology, CountsMatchTheFormulas) {
  const int n = GetParam();
  ClothParams p = ClothParams::classic();
  p.n = n;
  const ClothSystem cloth(p);
  const Springs& s = *cloth.find<Springs>();
  EXPECT_EQ(cloth.particleCount(), n * n);
  EXPECT_EQ(s.count(SpringKind::kStructural), 2 * n * (n - 1));
  EXPECT_EQ(s.count(SpringKind::kShear), 2 * (n - 1) * (n - 1));
  EXPECT_EQ(s.count(SpringKind::kFlex), 2 * n * (n - 2));
  EXPECT_EQ(s.count(SpringKind::kOther), 0);
}

TEST_P(ClothTopology, NoDuplicatesAndRestLengthsAreInitialLengths) {
  ClothParams p = ClothParams::classic();
  p.n = GetParam();
  const ClothSystem cloth(p);
  const Springs& s = *cloth.find<Springs>();
  const ConstPoints x = positions(cloth.state());
  std::set<std::pair<int, int>> seen;
  const double spacing = p.width / (p.n - 1);
  for (int k = 0; k < s.size(); ++k) {
    const int a = std::min(s.first(k), s.second(k)), b = std::max(s.first(k), s.second(k));
    EXPECT_NE(a, b);
    EXPECT_TRUE(seen.insert({a, b}).second) << "duplicate spring " << a << "-" << b;
    EXPECT_NEAR(s.restLength(k), (x.col(a) - x.col(b)).norm(), 1e-15);
    const double expected = s.kind(k) == SpringKind::kStructural ? spacing
                            : s.kind(k) == SpringKind::kShear    ? spacing * std::sqrt(2.0)
                                                                 : 2 * spacing;
    EXPECT_NEAR(s.restLength(k), expected, 1e-12) << toString(s.kind(k));
  }
}

// Every spring of a kind has the same rest length and stiffness to the bit, at any size (the
// springs' runs are then uniform: the kernel reads no per-spring parameters). Rest lengths
// taken from the particles' rounded positions differ in their last bits at most sizes.
TEST_P(ClothTopology, SpringsOfAKindShareOneRestLengthAndStiffness) {
  ClothParams p = ClothParams::classic();
  p.n = GetParam();
  const ClothSystem cloth(p);
  const Springs& s = *cloth.find<Springs>();
  std::set<std::pair<double, double>> byKind[4];
  for (int k = 0; k < s.size(); ++k)
    byKind[static_cast<int>(s.kind(k))].insert({s.restLength(k), s.stiffness(k)});
  for (const SpringKind kind : {SpringKind::kStructural, SpringKind::kShear, SpringKind::kFlex})
    EXPECT_EQ(byKind[static_cast<int>(kind)].size(), p.n > 2 || kind != SpringKind::kFlex ? 1u : 0u)
        << toString(kind);
}

TEST_P(ClothTopology, TwoTopCornersArePinned) {
  ClothParams p = ClothParams::classic();
  p.n = GetParam();
  const ClothSystem cloth(p);
  ASSERT_EQ(cloth.pins().size(), 2u);
  EXPECT_EQ(cloth.pins()[0].particle, cloth.indexOf(0, 0));
  EXPECT_EQ(cloth.pins()[1].particle, cloth.indexOf(0, p.n - 1));
  EXPECT_EQ(cloth.inverseMasses()[cloth.indexOf(0, 0)], 0.0);
}

INSTANTIATE_TEST_SUITE_P(Sizes, ClothTopology, ::testing::Values(2, 3, 8, 15, 64, 81, 128));

TEST(ClothSystem, RejectsSizeBelowTwo) {
  ClothParams p = ClothParams::classic();
  p.n = 1;
  EXPECT_THROW(ClothSystem{p}, std::invalid_argument);
}

}  // namespace
}  // namespace a3
