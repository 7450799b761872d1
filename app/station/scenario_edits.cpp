// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario_edits.h"

#include <algorithm>

namespace pdm::station {

Waypoint newWaypointAt(const Scenario& s, double x_m, double y_m) {
  Waypoint w;
  w.id = 1;
  for (const Waypoint& e : s.waypoints) w.id = std::max(w.id, e.id + 1);
  w.x_m = x_m;
  w.y_m = y_m;
  w.z_m = 500.0;
  for (auto it = s.waypoints.rbegin(); it != s.waypoints.rend(); ++it)
    if (it->id != 1) {
      w.z_m = it->z_m;
      break;
    }
  w.airspeed_mps = s.vehicle.default_airspeed_mps;
  w.bank_deg = s.vehicle.default_bank_deg;
  w.reward = 50.0;
  return w;
}

std::vector<int> routeWithWaypoint(const std::vector<int>& route, int id) {
  std::vector<int> out = route;
  if (out.size() >= 2 && out.back() == 1)
    out.insert(out.end() - 1, id);
  else
    out.push_back(id);
  return out;
}

Scenario withWaypoint(const Scenario& s, const Waypoint& w) {
  Scenario out = s;
  out.waypoints.push_back(w);
  out.initial_route = routeWithWaypoint(out.initial_route, w.id);
  return out;
}

Scenario withoutWaypoint(const Scenario& s, int id) {
  Scenario out = s;
  auto& wps = out.waypoints;
  wps.erase(std::remove_if(wps.begin(), wps.end(), [id](const Waypoint& w) { return w.id == id; }),
            wps.end());

  // Each fault on a leg through `id` moves to the leg that joins its neighbours, at the same fraction.
  const std::vector<int>& old_route = s.initial_route;
  for (MotorFault& f : out.faults) {
    if (f.onset.kind != FaultOnset::Kind::Leg) continue;
    for (std::size_t i = 1; i < old_route.size(); ++i) {
      if (old_route[i - 1] != f.onset.leg_from || old_route[i] != f.onset.leg_to) continue;
      if (f.onset.leg_to == id && i + 1 < old_route.size()) f.onset.leg_to = old_route[i + 1];
      if (f.onset.leg_from == id && i >= 2) f.onset.leg_from = old_route[i - 2];
      break;
    }
  }
  std::vector<int> route;
  for (int r : old_route)
    if (r != id && (route.empty() || route.back() != r)) route.push_back(r);
  out.initial_route = route;
  return out;
}

}  // namespace pdm::station
