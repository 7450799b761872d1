// SPDX-License-Identifier: GPL-3.0-or-later
// The route CSV: header, one row per route entry (final home included), RFC 4180 quoting, predictions or
// empty fields.
#include <gtest/gtest.h>

#include <string>

#include "io/route_export.h"
#include "route_export_test_support.h"

namespace pdm {
namespace {

using test::exportOf;
using test::splitLines;
using test::splitOn;

TEST(RouteCsvWriter, HeaderThenOneRowPerRouteEntry) {
  RouteExport e = exportOf(RouteFormat::Csv);
  e.arrivals = test::sampleArrivals();
  const auto lines = splitLines(writeRouteCsv(e));
  ASSERT_EQ(lines.size(), 1 + e.route.size());
  EXPECT_EQ(lines[0],
            "id,name,x_m,y_m,z_m,lat_deg,lon_deg,alt_rel_m,airspeed_mps,reward,arrival_t_s,soc,motor_temp_c");
  EXPECT_EQ(lines[1].substr(0, 2), "3,");
  EXPECT_EQ(lines[2].substr(0, 5), "1234,");
  EXPECT_EQ(lines[4].substr(0, 7), "1,Home,");
}

TEST(RouteCsvWriter, RowsHoldPositionsAndPredictions) {
  RouteExport e = exportOf(RouteFormat::Csv);
  e.arrivals = test::sampleArrivals();
  const auto lines = splitLines(writeRouteCsv(e));
  const auto f = splitOn(lines[2], ',');
  ASSERT_EQ(f.size(), 13u) << lines[2];
  EXPECT_EQ(f[2], "12345.5");
  EXPECT_EQ(f[3], "-4321.25");
  EXPECT_EQ(f[4], "1234.5");
  EXPECT_EQ(f[5].size(), f[5].find('.') + 9) << "8 decimals: " << f[5];
  EXPECT_EQ(f[7], "1234.5");  // alt_rel_m
  EXPECT_EQ(f[8], "35");
  EXPECT_EQ(f[9], "95");
  EXPECT_EQ(f[10], "1500");
  EXPECT_EQ(f[11], "0.5");
  EXPECT_EQ(f[12], "66");
  const auto unreached = splitOn(lines[3], ',');
  ASSERT_EQ(unreached.size(), 13u) << lines[3];
  EXPECT_EQ(unreached[10], "");
  EXPECT_EQ(unreached[11], "");
  EXPECT_EQ(unreached[12], "");
}

TEST(RouteCsvWriter, QuotesNamesWithCommasAndQuotes) {
  const auto lines = splitLines(writeRouteCsv(exportOf(RouteFormat::Csv)));
  EXPECT_EQ(lines[1].rfind("3,\"Ridge, \"\"north\"\"\",-2300,-500,850,", 0), 0u) << lines[1];
}

TEST(RouteCsvWriter, WithoutPredictionsTheLastColumnsAreEmpty) {
  const auto lines = splitLines(writeRouteCsv(exportOf(RouteFormat::Csv)));
  EXPECT_EQ(lines[4].substr(lines[4].size() - 3), ",,,");
}

}  // namespace
}  // namespace pdm
