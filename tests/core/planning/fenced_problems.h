// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small replanning problems with a geofence and a rally point for the planner and bound tests: the random
// scenarios of small_problems.h with a no-fly circle over the middle of a leg between two of their
// waypoints (clear of every waypoint and of home), some inside an inclusion box, and a rally point.
#include <algorithm>
#include <cmath>

#include "mission/fence_geometry.h"
#include "small_problems.h"

namespace pdm::test {

// A no-fly circle of margin `margin_m` over the middle of the leg a -> b, as large as keeps 100 m of
// clearance from every waypoint and home; nothing when it would be under 150 m.
inline bool addNoFlyZone(Scenario& s, int a, int b, double margin_m) {
  const Waypoint& wa = *s.findWaypoint(a);
  const Waypoint& wb = *s.findWaypoint(b);
  const double cx = 0.5 * (wa.x_m + wb.x_m), cy = 0.5 * (wa.y_m + wb.y_m);
  double r = 0.3 * std::hypot(wb.x_m - wa.x_m, wb.y_m - wa.y_m);
  for (const Waypoint& w : s.waypoints)
    r = std::min(r, std::hypot(w.x_m - cx, w.y_m - cy) - margin_m - 100.0);
  if (r < 150.0) return false;
  if (!s.geofence) s.geofence = Geofence{};
  s.geofence->margin_m = margin_m;
  s.geofence->circles.push_back({false, cx, cy, r});
  return true;
}

inline std::vector<NamedProblem> fencedProblems() {
  std::vector<NamedProblem> out;
  const std::pair<int, int> sizes[] = {{5, 2}, {6, 2}, {7, 1}, {7, 2}, {6, 4}, {7, 4}};
  for (const auto& [n, seed] : sizes) {
    Scenario s = randomScenario(n, seed);
    s.vehicle.motor_thermal_inertia_j_per_k *= 2.0;  // more routes feasible: more legs meet the zones
    int zones = 0;
    // Not over the leg 2 -> 3 the fault strikes on: the aircraft would start inside the zone.
    for (int a = 2; a <= n && zones < 2; ++a)
      for (int b = a + 1; b <= n && zones < 2; ++b)
        if (a != 2 || b != 3) zones += addNoFlyZone(s, a, b, 50.0) ? 1 : 0;
    if (seed % 2 == 0) {
      // An inclusion box 1.5 km around every waypoint.
      double lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
      for (const Waypoint& w : s.waypoints)
        lo_x = std::min(lo_x, w.x_m), hi_x = std::max(hi_x, w.x_m), lo_y = std::min(lo_y, w.y_m),
        hi_y = std::max(hi_y, w.y_m);
      s.geofence->polygons.push_back({true,
                                      {{lo_x - 1500, lo_y - 1500},
                                       {hi_x + 1500, lo_y - 1500},
                                       {hi_x + 1500, hi_y + 1500},
                                       {lo_x - 1500, hi_y + 1500}}});
    }
    // A rally point a third of the way from home to waypoint 2, where it keeps the fence.
    const Waypoint& w2 = *s.findWaypoint(2);
    RallyPoint r{100 + n, "field", w2.x_m / 3.0, w2.y_m / 3.0, 0.0};
    if (FenceGeometry(*s.geofence).keeps(Vec2{r.x_m, r.y_m}, 100.0)) s.rally_points.push_back(r);
    out.push_back({"random " + std::to_string(n) + " wp seed " + std::to_string(seed) + " fenced",
                   buildReplanningProblem(s)});
  }
  return out;
}

}  // namespace pdm::test
