// SPDX-License-Identifier: GPL-3.0-or-later
// The QGC WPL 110 writer against what Mission Planner, QGroundControl (split on TAB, exactly 12 fields, every
// line an item) and pymavlink (int() of the integer fields) accept.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "io/geodesy.h"
#include "io/route_export.h"
#include "route_export_test_support.h"

namespace pdm {
namespace {

using test::exportOf;
using test::splitLines;
using test::splitOn;

const std::regex kInteger("-?[0-9]+");
const std::regex kEightDecimals("-?[0-9]+\\.[0-9]{8}");
const std::regex kDecimal("-?[0-9]+(\\.[0-9]+)?");

std::vector<std::vector<std::string>> rows(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  const auto lines = splitLines(text);
  for (std::size_t i = 1; i < lines.size(); ++i) out.push_back(splitOn(lines[i], '\t'));
  return out;
}

TEST(WaypointsWriter, HeaderThenTwelveTabSeparatedFieldsPerLine) {
  const std::string text = writeWaypointsFile(exportOf(RouteFormat::Waypoints));
  const auto lines = splitLines(text);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines[0], "QGC WPL 110");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    EXPECT_EQ(splitOn(lines[i], '\t').size(), 12u) << "line " << i + 1 << ": " << lines[i];
    EXPECT_EQ(lines[i].find(' '), std::string::npos) << "line " << i + 1 << " holds a space";
  }
}

TEST(WaypointsWriter, NoBlankLinesNoCommentsOneFinalNewline) {
  const std::string text = writeWaypointsFile(exportOf(RouteFormat::Waypoints));
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find("\n\n"), std::string::npos);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find('#'), std::string::npos);
}

TEST(WaypointsWriter, IntegerFieldsAreIntegersAndLatLonHaveEightDecimals) {
  for (bool land : {false, true}) {
    for (const auto& f : rows(writeWaypointsFile(exportOf(RouteFormat::Waypoints, land)))) {
      ASSERT_EQ(f.size(), 12u);
      for (int i : {0, 1, 2, 3, 11})
        EXPECT_TRUE(std::regex_match(f[i], kInteger)) << "field " << i << ": " << f[i];
      for (int i : {8, 9})
        EXPECT_TRUE(std::regex_match(f[i], kEightDecimals)) << "field " << i << ": " << f[i];
      for (int i : {4, 5, 6, 7, 10})
        EXPECT_TRUE(std::regex_match(f[i], kDecimal)) << "field " << i << ": " << f[i];
    }
  }
}

TEST(WaypointsWriter, RowZeroIsHomeInAmsl) {
  const auto r = rows(writeWaypointsFile(exportOf(RouteFormat::Waypoints)));
  ASSERT_FALSE(r.empty());
  const auto& home = r[0];
  EXPECT_EQ(home[0], "0");
  EXPECT_EQ(home[1], "1");  // current
  EXPECT_EQ(home[2], "0");  // MAV_FRAME_GLOBAL: AMSL
  EXPECT_EQ(home[3], "16");
  EXPECT_EQ(home[8], "37.08600000");
  EXPECT_EQ(home[9], "-76.38100000");
  EXPECT_DOUBLE_EQ(std::stod(home[10]), 3.0);
}

TEST(WaypointsWriter, RouteRowsAreRelativeWaypointsInOrderThenReturnToLaunch) {
  const RouteExport e = exportOf(RouteFormat::Waypoints);
  const auto all = rows(writeWaypointsFile(e));
  // home row + route without final home, each waypoint after its DO_CHANGE_SPEED, + RTL
  ASSERT_EQ(all.size(), 2 * e.route.size());
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i][0], std::to_string(i)) << "indices count up";
  std::vector<std::vector<std::string>> r{all[0]};
  for (const auto& f : all)
    if (f[3] == "16" && f[0] != "0") r.push_back(f);
  r.push_back(all.back());
  const LocalFrame frame(e.scenario.home);
  for (std::size_t i = 0; i + 1 < e.route.size(); ++i) {
    const Waypoint& w = *e.scenario.findWaypoint(e.route[i]);
    const GeodeticPoint g = frame.toGeodetic(w.x_m, w.y_m, w.z_m);
    const auto& f = r[i + 1];
    EXPECT_EQ(f[1], "0");
    EXPECT_EQ(f[2], "3");
    EXPECT_EQ(f[3], "16");
    EXPECT_NEAR(std::stod(f[8]), g.lat_deg, 0.51e-8);
    EXPECT_NEAR(std::stod(f[9]), g.lon_deg, 0.51e-8);
    EXPECT_NEAR(std::stod(f[10]), w.z_m, 1e-6);
    EXPECT_EQ(f[11], "1");
  }
  EXPECT_EQ(r.back()[3], "20");
}

TEST(WaypointsWriter, LandRowIsAtHomeAtZeroRelativeAltitude) {
  const auto r = rows(writeWaypointsFile(exportOf(RouteFormat::Waypoints, true)));
  const auto& land = r.back();
  EXPECT_EQ(land[3], "21");
  EXPECT_EQ(land[2], "3");
  EXPECT_EQ(land[8], "37.08600000");
  EXPECT_EQ(land[9], "-76.38100000");
  EXPECT_DOUBLE_EQ(std::stod(land[10]), 0.0);
}

}  // namespace
}  // namespace pdm
