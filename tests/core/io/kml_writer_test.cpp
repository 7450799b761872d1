// SPDX-License-Identifier: GPL-3.0-or-later
// The KML writer: one LineString with absolute altitudes (home AMSL + z), lon,lat,alt tuples without spaces,
// a Point placemark per waypoint with its id and reward, XML escaping.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>

#include "io/geodesy.h"
#include "io/route_export.h"
#include "route_export_test_support.h"

namespace pdm {
namespace {

using test::exportOf;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

std::string between(const std::string& text, const std::string& open, const std::string& close,
                    std::size_t from = 0) {
  const std::size_t a = text.find(open, from);
  if (a == std::string::npos) return "";
  const std::size_t b = text.find(close, a + open.size());
  return b == std::string::npos ? "" : text.substr(a + open.size(), b - a - open.size());
}

std::vector<std::string> tuples(const std::string& coordinates) {
  std::vector<std::string> out;
  std::istringstream in(coordinates);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

TEST(KmlWriter, IsKml22WithOneLineString) {
  const std::string kml = writeKml(exportOf(RouteFormat::Kml));
  EXPECT_EQ(kml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", 0), 0u);
  EXPECT_NE(kml.find("<kml xmlns=\"http://www.opengis.net/kml/2.2\">"), std::string::npos);
  EXPECT_EQ(count(kml, "<LineString>"), 1);
  EXPECT_EQ(kml.substr(kml.size() - 7), "</kml>\n");
}

TEST(KmlWriter, LineStringTuplesAreLonLatAbsoluteAltWithoutSpaces) {
  const RouteExport e = exportOf(RouteFormat::Kml);
  const std::string kml = writeKml(e);
  const std::string line = between(kml, "<LineString>", "</LineString>");
  EXPECT_NE(line.find("<altitudeMode>absolute</altitudeMode>"), std::string::npos);
  const auto t = tuples(between(line, "<coordinates>", "</coordinates>"));
  ASSERT_EQ(t.size(), e.route.size());  // final home included: the line ends where the aircraft does
  const std::regex tuple_re("(-?[0-9]+\\.[0-9]+),(-?[0-9]+\\.[0-9]+),(-?[0-9]+\\.[0-9]+)");
  const LocalFrame frame(e.scenario.home);
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(t[i], m, tuple_re)) << "tuple " << i << ": '" << t[i] << "'";
    const Waypoint& w = *e.scenario.findWaypoint(e.route[i]);
    const GeodeticPoint g = frame.toGeodetic(w.x_m, w.y_m, w.z_m);
    EXPECT_NEAR(std::stod(m[1]), g.lon_deg, 1e-8) << "longitude first";
    EXPECT_NEAR(std::stod(m[2]), g.lat_deg, 1e-8);
    EXPECT_NEAR(std::stod(m[3]), e.scenario.home.alt_amsl_m + w.z_m, 1e-3) << "absolute = home AMSL + z";
  }
}

TEST(KmlWriter, APointPlacemarkPerWaypointWithIdAndReward) {
  const RouteExport e = exportOf(RouteFormat::Kml);
  const std::string kml = writeKml(e);
  EXPECT_EQ(count(kml, "<Point>"), 4);  // 3, 1234, 2 and home
  EXPECT_EQ(count(kml, "<Placemark>"), 5);
  EXPECT_NE(kml.find("<Data name=\"id\"><value>1234</value></Data>"), std::string::npos);
  EXPECT_NE(kml.find("<Data name=\"reward\"><value>46.5</value></Data>"), std::string::npos);
  const std::string point = between(kml, "<Point>", "</Point>");
  EXPECT_NE(point.find("<altitudeMode>absolute</altitudeMode>"), std::string::npos);
  EXPECT_EQ(tuples(between(point, "<coordinates>", "</coordinates>")).size(), 1u);
}

TEST(KmlWriter, EscapesNamesForXml) {
  const std::string kml = writeKml(exportOf(RouteFormat::Kml));
  EXPECT_NE(kml.find("<name>Export &lt;test&gt; &amp; co</name>"), std::string::npos);
  EXPECT_NE(kml.find("Ridge, &quot;north&quot;"), std::string::npos);
  EXPECT_EQ(kml.find("<test>"), std::string::npos);
}

}  // namespace
}  // namespace pdm
