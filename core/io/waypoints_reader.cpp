// SPDX-License-Identifier: GPL-3.0-or-later
// QGC WPL 110 .waypoints import. Reads what Mission Planner, QGroundControl and pymavlink write: the
// "QGC WPL 110" header, then 12 fields a line separated by TABs (or spaces, as pymavlink accepts), row 0 the
// home position. Blank and '#' comment lines are skipped as pymavlink does. Numbers are read with
// std::from_chars, so the locale never changes their meaning.
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "io/mission_item_import.h"
#include "io/route_import.h"

namespace pdm {
namespace {

constexpr const char* kFieldNames[12] = {"index", "current", "frame", "command", "p1",  "p2",
                                         "p3",    "p4",      "lat",   "lon",     "alt", "autocontinue"};
constexpr bool kIntegerField[12] = {true,  true,  true,  true,  false, false,
                                    false, false, false, false, false, true};

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == '\t' || line[i] == ' ')) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != '\t' && line[i] != ' ') ++i;
    fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out(s.substr(0, kMax));
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  return "\"" + out + (s.size() > kMax ? "...\"" : "\"");
}

bool parseInteger(std::string_view s, long long& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

bool parseReal(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

std::string lineName(std::size_t n) {
  return "line " + std::to_string(n);
}

}  // namespace

RouteImportResult parseWaypointsText(std::string_view text, const RouteImportOptions& options) {
  IssueList issues;
  MissionItemImporter importer(issues, options.strict);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte order mark

  std::size_t line_no = 0, pos = 0;
  bool header_seen = false;
  int row = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string where = lineName(line_no);

    if (!header_seen) {
      header_seen = true;
      std::string_view header = line;
      while (!header.empty() && (header.back() == ' ' || header.back() == '\t')) header.remove_suffix(1);
      if (header != "QGC WPL 110") {
        importer.issue(where, "the first line must be \"QGC WPL 110\" (found " + quoted(header) +
                                  "); this is not a QGC WPL 110 waypoints file");
        break;
      }
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string_view::npos || line.front() == '#') continue;

    const std::vector<std::string_view> fields = splitFields(line);
    if (fields.size() != 12) {
      importer.issue(where,
                     "must have 12 TAB-separated fields (index, current, frame, command, p1-p4, lat, lon, "
                     "alt, autocontinue), found " +
                         std::to_string(fields.size()));
      continue;
    }
    long long ints[12] = {};
    double reals[12] = {};
    bool fields_ok = true;
    for (int f = 0; f < 12; ++f) {
      const bool ok = kIntegerField[f] ? parseInteger(fields[f], ints[f]) : parseReal(fields[f], reals[f]);
      if (!ok) {
        importer.issue(where, "field " + std::to_string(f + 1) + " (" + kFieldNames[f] + ") must be " +
                                  (kIntegerField[f] ? "an integer" : "a number") + " (found " +
                                  quoted(fields[f]) + ")");
        fields_ok = false;
      }
    }
    const int this_row = row++;
    if (!fields_ok) continue;
    if (ints[3] < 0 || ints[3] > 65535 || ints[2] < 0 || ints[2] > 255) {
      importer.issue(where, "command must be in [0, 65535] and frame in [0, 255]");
      continue;
    }
    if (this_row == 0) {
      // Row 0 is the home position, altitude AMSL, whatever its frame says.
      importer.setHome(reals[8], reals[9], reals[10], where);
      continue;
    }
    MissionItemFields item;
    item.sequence = static_cast<int>(ints[0]);
    item.frame = static_cast<int>(ints[2]);
    item.command = static_cast<int>(ints[3]);
    item.param1 = reals[4];
    item.param2 = reals[5];
    item.lat_deg = reals[8];
    item.lon_deg = reals[9];
    item.alt_m = reals[10];
    importer.add(item, {where, where, where, where});
  }
  if (!header_seen)
    importer.issue("", "the file is empty; expected a \"QGC WPL 110\" header line");
  else if (row == 0 && !importer.hasIssues())
    importer.issue("", "no home row (row 0) after the header");
  return importer.finish();
}

}  // namespace pdm
