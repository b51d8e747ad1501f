// The internal tick chooser (render/ticks.h).
#include <gtest/gtest.h>

#include "ticks.h"

namespace phplan::render {
namespace {

TEST(RenderTicks, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  const Ticks unit = nice_ticks(0, 10, 5);
  EXPECT_EQ(unit.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(unit.decimals, 0);
  const Ticks small = nice_ticks(-0.021, 0.021, 8);
  ASSERT_GE(small.values.size(), 2u);
  EXPECT_NEAR(small.values[1] - small.values[0], 0.005, 1e-15);
  EXPECT_EQ(small.decimals, 3);
  const Ticks odd = nice_ticks(3.7, 61.2, 3);
  EXPECT_NEAR(odd.values[1] - odd.values[0], 20, 1e-12);
  EXPECT_DOUBLE_EQ(odd.values.front(), 20);
}

TEST(RenderTicks, LabelsHaveTheTickDecimalsAndNoNegativeZero) {
  EXPECT_EQ(tick_label(0.005, 3), "0.005");
  EXPECT_EQ(tick_label(-1e-17, 2), "0.00");
  EXPECT_EQ(tick_label(-2.5, 1), "-2.5");
  EXPECT_EQ(tick_label(120, 0), "120");
}

}  // namespace
}  // namespace phplan::render
