// SPDX-License-Identifier: GPL-3.0-or-later
// KML 2.2 (docs/formats.md#route-files-in-the-station-file-menu) as Google Earth reads it: the route as one LineString, a Point per
// waypoint; `altitudeMode` absolute (above sea level) with alt = home AMSL + z; coordinate tuples
// "lon,lat,alt" with no space inside a tuple (a space separates tuples).
#include <set>
#include <string>
#include <string_view>

#include "io/number_text.h"
#include "io/route_export.h"

namespace pdm {
namespace {

std::string xmlEscaped(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

std::string tuple(const GeodeticPoint& g) {
  return fixedNumber(g.lon_deg, 8) + ',' + fixedNumber(g.lat_deg, 8) + ',' + fixedNumber(g.alt_amsl_m, 3);
}

}  // namespace

std::string writeKml(const RouteExport& e) {
  const std::vector<RoutePoint> points = routePoints(e);
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n";
  out += "  <Document>\n";
  out += "    <name>" + xmlEscaped(e.scenario.name.empty() ? "PDM Station route" : e.scenario.name) +
         "</name>\n";
  const std::string_view end = routeEndName(e);
  out += "    <description>Route " + idListText(e.route) + " after the fault, then " +
         (end == "land_at_rally" ? "land at rally point " + integerText(e.route.back())
          : end == "land"        ? std::string("land at home")
                                 : std::string("return to launch")) +
         "</description>\n";
  out += "    <Placemark>\n";
  out += "      <name>Route " + idListText(e.route) + "</name>\n";
  out += "      <LineString>\n";
  out += "        <altitudeMode>absolute</altitudeMode>\n";
  out += "        <coordinates>";
  const std::vector<RoutePoint> track = trackPoints(e);
  for (std::size_t i = 0; i < track.size(); ++i) out += (i == 0 ? "" : " ") + tuple(track[i].geo);
  out += "</coordinates>\n";
  out += "      </LineString>\n";
  out += "    </Placemark>\n";

  std::set<int> written;
  for (const RoutePoint& p : points) {
    const Waypoint& w = p.waypoint;
    if (!written.insert(w.id).second) continue;
    const std::string label = integerText(w.id) + (w.name.empty() ? "" : " " + w.name);
    out += "    <Placemark>\n";
    out += "      <name>" + xmlEscaped(label) + "</name>\n";
    const double reward = p.rally ? 0.0 : w.reward;
    out += "      <description>" + std::string(p.rally ? "rally point " : "waypoint ") + xmlEscaped(label) +
           ", reward " + shortestNumber(reward) + "</description>\n";
    out += "      <ExtendedData>\n";
    out += "        <Data name=\"id\"><value>" + integerText(w.id) + "</value></Data>\n";
    out += "        <Data name=\"reward\"><value>" + shortestNumber(reward) + "</value></Data>\n";
    out += "        <Data name=\"alt_rel_m\"><value>" + shortestNumber(w.z_m) + "</value></Data>\n";
    out += "      </ExtendedData>\n";
    out += "      <Point>\n";
    out += "        <altitudeMode>absolute</altitudeMode>\n";
    out += "        <coordinates>" + tuple(p.geo) + "</coordinates>\n";
    out += "      </Point>\n";
    out += "    </Placemark>\n";
  }
  out += "  </Document>\n";
  out += "</kml>\n";
  return out;
}

}  // namespace pdm
