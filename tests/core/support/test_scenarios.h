// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Scenarios for tests: the bundled files, and small hand-made variations built from them.
#include <gtest/gtest.h>

#include <string>

#include "io/scenario_io.h"
#include "mission/scenario.h"

namespace pdm::test {

inline Scenario bundledScenario(const std::string& name) {
  const ScenarioLoadResult r = loadScenarioFile(std::string(PDM_SOURCE_DIR) + "/scenarios/" + name + ".json");
  if (!r.ok()) {
    ADD_FAILURE() << "cannot load bundled scenario " << name << ": "
                  << (r.issues.empty() ? std::string("?") : r.issues.front().toString());
    return {};
  }
  return *r.scenario;
}

// Home plus one waypoint, initial route 1 -> 2 -> 1, no fault.
inline Scenario twoWaypointScenario(double x_m, double y_m, double z_m, double airspeed_mps,
                                    double bank_deg) {
  Scenario s = bundledScenario("paper-07wp");
  s.waypoints.resize(1);
  Waypoint w;
  w.id = 2;
  w.x_m = x_m;
  w.y_m = y_m;
  w.z_m = z_m;
  w.airspeed_mps = airspeed_mps;
  w.bank_deg = bank_deg;
  w.reward = 10;
  s.waypoints.push_back(w);
  s.initial_route = {1, 2, 1};
  s.faults.clear();
  return s;
}

}  // namespace pdm::test
