// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Fixtures of the route export and import tests: a small scenario built in code (independent of the bundled
// files), its export with predictions, a scoped comma-decimal locale, and line/field helpers.
#include <gtest/gtest.h>

#include <clocale>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

#include "io/route_export.h"
#include "mission/scenario.h"

namespace pdm::test {

// Home at the paper's anchor; waypoint 1234 exercises digit grouping, waypoint 3 XML/CSV escaping.
inline Scenario exportScenario() {
  Scenario s;
  s.name = "Export <test> & co";
  s.home = {37.0860, -76.3810, 3.0};
  s.waypoints = {
      {1, "Home", 0, 0, 0, 30, 20, 41},
      {2, "", 500, 2500, 450, 30, 10, 52},
      {3, "Ridge, \"north\"", -2300, -500, 850, 40, 30, 46.5},
      {1234, "", 12345.5, -4321.25, 1234.5, 35, 20, 95},
  };
  s.initial_route = {1, 2, 3, 1234, 1};
  return s;
}

inline RouteExport exportOf(RouteFormat format, bool land = false) {
  RouteExport e;
  e.scenario = exportScenario();
  e.route = {3, 1234, 2, 1};
  e.options.format = format;
  e.options.land = land;
  return e;
}

inline std::vector<WaypointArrival> sampleArrivals() {
  return {{812.5, 0.75, 61.25},
          {1500.0, 0.5, 66.0},
          {std::nullopt, std::nullopt, std::nullopt},
          {std::nullopt, std::nullopt, std::nullopt}};
}

inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return lines;
}

inline std::vector<std::string> splitOn(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.push_back("");
  return out;
}

// Sets the C and C++ global locales to de_DE.UTF-8 (decimal comma, '.' digit grouping) for one scope.
// A missing locale is a failure, never a skip: packaging/install-deps.sh generates it.
class CommaLocale {
 public:
  CommaLocale() : old_global_(std::locale()) {
    if (const char* old = std::setlocale(LC_ALL, nullptr)) old_c_ = old;
    if (!std::setlocale(LC_ALL, "de_DE.UTF-8")) {
      ADD_FAILURE() << "locale de_DE.UTF-8 is not installed; run packaging/install-deps.sh (it generates it)";
      return;
    }
    try {
      std::locale::global(std::locale("de_DE.UTF-8"));
      active_ = true;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "std::locale(\"de_DE.UTF-8\") failed: " << e.what();
    }
  }
  ~CommaLocale() {
    std::locale::global(old_global_);
    std::setlocale(LC_ALL, old_c_.c_str());
  }
  CommaLocale(const CommaLocale&) = delete;
  CommaLocale& operator=(const CommaLocale&) = delete;
  [[nodiscard]] bool active() const { return active_; }

 private:
  std::locale old_global_;
  std::string old_c_ = "C";
  bool active_ = false;
};

}  // namespace pdm::test
