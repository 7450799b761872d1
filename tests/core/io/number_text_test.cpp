// SPDX-License-Identifier: GPL-3.0-or-later
// Number text of the export formats: round trip, plain digits, fixed decimals without "-0", and the same
// text under a comma-decimal locale.
#include "io/number_text.h"

#include <gtest/gtest.h>

#include <string>

#include "route_export_test_support.h"

namespace pdm {
namespace {

TEST(NumberText, ShortestReadsBackAndAvoidsExponentsInTheUsualRange) {
  EXPECT_EQ(shortestNumber(12.5), "12.5");
  EXPECT_EQ(shortestNumber(-3.0), "-3");
  EXPECT_EQ(shortestNumber(0.0), "0");
  EXPECT_EQ(shortestNumber(-0.0), "0");
  EXPECT_EQ(shortestNumber(800000.0), "800000");
  EXPECT_EQ(shortestNumber(1e-7), "1e-07");
  for (double v : {0.1, 37.09896655202403, -76.3382572105308, 1.0 / 3.0, 123456789.125, 6.02e23})
    EXPECT_EQ(std::stod(shortestNumber(v)), v) << shortestNumber(v);
}

TEST(NumberText, FixedHasExactlyTheDecimalsAndNoNegativeZero) {
  EXPECT_EQ(fixedNumber(37.086, 8), "37.08600000");
  EXPECT_EQ(fixedNumber(-76.381, 8), "-76.38100000");
  EXPECT_EQ(fixedNumber(-1e-12, 8), "0.00000000");
  EXPECT_EQ(fixedNumber(-0.0, 3), "0.000");
  EXPECT_EQ(fixedNumber(2.5, 0), "2");  // round half to even, as printf
  EXPECT_EQ(integerText(-1234567), "-1234567");
}

TEST(NumberText, CommaLocaleChangesNothing) {
  test::CommaLocale german;
  ASSERT_TRUE(german.active());
  EXPECT_EQ(shortestNumber(1234.5), "1234.5");
  EXPECT_EQ(fixedNumber(1234.5, 2), "1234.50");
  EXPECT_EQ(integerText(1234567), "1234567");
  EXPECT_EQ(finiteNumber("0.5"), 0.5);  // strtod would stop at the '.' here
}

TEST(NumberText, FiniteNumberTakesTheWholeTextOrNothing) {
  EXPECT_EQ(finiteNumber("-3"), -3.0);
  EXPECT_EQ(finiteNumber("1e-9"), 1e-9);
  for (const char* bad : {"", "abc", "0.5s", " 1", "inf", "nan", "1e999", "0,5"})
    EXPECT_FALSE(finiteNumber(bad).has_value()) << bad;
}

}  // namespace
}  // namespace pdm

namespace pdm {

TEST(NumberText, IdListsJoinWithTheSeparator) {
  EXPECT_EQ(idListText({4, 8, 1}), "4,8,1");
  EXPECT_EQ(idListText({4, 8, 1}, " → "), "4 → 8 → 1");
  EXPECT_EQ(idListText({}), "");
}

}  // namespace pdm
