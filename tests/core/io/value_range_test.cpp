// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/value_range.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pdm {
namespace {

TEST(ValueRange, OpenAndClosedEnds) {
  EXPECT_FALSE(ValueRange::positive().contains(0.0));
  EXPECT_TRUE(ValueRange::positive().contains(1e-300));
  EXPECT_TRUE(ValueRange::nonNegative().contains(0.0));
  EXPECT_FALSE(ValueRange::nonNegative().contains(-1e-300));
  EXPECT_TRUE(ValueRange::fraction().contains(1.0));
  EXPECT_FALSE(ValueRange::fraction().contains(0.0));
  EXPECT_FALSE(ValueRange::open(0, 90).contains(90));
  EXPECT_TRUE(ValueRange::closed(-500, 20000).contains(-500));
  EXPECT_FALSE(ValueRange::closed(-500, 20000).contains(20000.5));
}

TEST(ValueRange, NanIsInNoRange) {
  EXPECT_FALSE(ValueRange::any().contains(std::nan("")));
  EXPECT_FALSE(ValueRange::positive().contains(std::nan("")));
}

TEST(ValueRange, DescribesTheRule) {
  EXPECT_EQ(ValueRange::positive().describe(), "must be > 0");
  EXPECT_EQ(ValueRange::nonNegative().describe(), "must be >= 0");
  EXPECT_EQ(ValueRange::fraction().describe(), "must be in (0, 1]");
  EXPECT_EQ(ValueRange::closed(-1e6, 1e6).describe(), "must be in [-1000000, 1000000]");
  EXPECT_EQ(ValueRange::open(-273.15, 1000).describe(), "must be in (-273.15, 1000)");
  EXPECT_EQ((ValueRange{-ValueRange::kInf, 5, false, true}).describe(), "must be < 5");
}

}  // namespace
}  // namespace pdm
