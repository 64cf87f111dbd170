#include "render/axes.h"

#include <gtest/gtest.h>

namespace fcd {
namespace {

TEST(Axes, NiceTicksUseStepsOfOneTwoFive) {
  const Ticks t = niceTicks(0, 180, 5);
  EXPECT_DOUBLE_EQ(t.step, 50);
  EXPECT_EQ(t.values, (std::vector<double>{0, 50, 100, 150}));
  EXPECT_DOUBLE_EQ(t.lo, 0);
  EXPECT_DOUBLE_EQ(t.hi, 180);
  const Ticks u = niceTicks(0, 1, 5);
  EXPECT_DOUBLE_EQ(u.step, 0.2);
  ASSERT_EQ(u.values.size(), 6u);
  EXPECT_NEAR(u.values.back(), 1.0, 1e-15);
  const Ticks s = niceTicks(0.37, 1.03, 5);
  EXPECT_DOUBLE_EQ(s.step, 0.2);
  EXPECT_NEAR(s.values.front(), 0.4, 1e-15);
  EXPECT_NEAR(s.values.back(), 1.0, 1e-15);
}

TEST(Axes, ExtremeRangesGiveFewTicksAndNoHang) {
  EXPECT_LE(niceTicks(-1.7e308, 1.7e308, 5).values.size(), 10u);
  EXPECT_LE(niceTicks(5e-324, 1e-323, 5).values.size(), 1000u);
  const Ticks t = niceTicks(0, 1e300, 5);
  EXPECT_EQ(t.values.size(), 6u);
}

TEST(Axes, EmptySpanIsWidened) {
  const Ticks t = niceTicks(5, 5, 5);
  EXPECT_LT(t.lo, 5);
  EXPECT_GT(t.hi, 5);
  EXPECT_FALSE(t.values.empty());
}

TEST(Axes, TickLabels) {
  EXPECT_EQ(tickLabel(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(tickLabel(150, 50), "150");
  EXPECT_EQ(tickLabel(-1e-17, 0.2), "0.0");
  EXPECT_EQ(tickLabel(0.25, 0.05), "0.25");
  // Tiny and huge steps switch to scientific notation with just enough digits.
  EXPECT_EQ(tickLabel(5e-13, 5e-13), "5e-13");
  EXPECT_EQ(tickLabel(1.5e-12, 5e-13), "1.5e-12");
  EXPECT_EQ(tickLabel(2e8, 5e7), "2e+08");
  EXPECT_EQ(tickLabel(2.5e8, 5e7), "2.5e+08");
  EXPECT_EQ(tickLabel(0, 5e7), "0");
}

}  // namespace
}  // namespace fcd
