// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/route_target.h"

namespace pdm {

Waypoint rallyTarget(const Scenario& scenario, const RallyPoint& rally) {
  Waypoint w;
  w.id = rally.id;
  w.name = rally.name;
  w.x_m = rally.x_m;
  w.y_m = rally.y_m;
  w.z_m = rally.z_m;
  if (const Waypoint* home = scenario.findWaypoint(1)) {
    w.airspeed_mps = home->airspeed_mps;
    w.bank_deg = home->bank_deg;
    w.reward = -home->reward;
  } else {
    w.airspeed_mps = scenario.vehicle.default_airspeed_mps;
    w.bank_deg = scenario.vehicle.default_bank_deg;
  }
  return w;
}

std::optional<Waypoint> routeTarget(const Scenario& scenario, int id) {
  if (const Waypoint* w = scenario.findWaypoint(id)) return *w;
  if (const RallyPoint* r = scenario.findRallyPoint(id)) return rallyTarget(scenario, *r);
  return std::nullopt;
}

}  // namespace pdm
