// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/fence_warnings.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "mission/fence_geometry.h"
#include "mission/mission_flight.h"
#include "model/vehicle_model.h"

namespace pdm {
namespace {

std::string where(const FenceGeometry& fence, int zone) {
  const FenceGeometry::Zone& z = fence.zones()[static_cast<std::size_t>(zone)];
  return std::string(z.inclusion ? "outside the inclusion zone " : "inside the exclusion zone ") + z.path +
         (fence.margin() > 0.0 ? " (or within its margin)" : "");
}

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", t);
  return buf;
}

}  // namespace

std::vector<FenceWarning> fenceWarnings(const Scenario& s) {
  std::vector<FenceWarning> out;
  if (!s.geofence || s.geofence->empty()) return out;
  const FenceGeometry fence(*s.geofence);
  for (std::size_t i = 0; i < s.waypoints.size(); ++i) {
    const Waypoint& w = s.waypoints[i];
    if (const int z = fence.breachedBy(Vec2{w.x_m, w.y_m}); z >= 0 && w.id != 1)
      out.push_back({"/waypoints/" + std::to_string(i), "waypoint " + std::to_string(w.id) + " lies " +
                                                            where(fence, z) + ": no route can reach it"});
  }
  for (std::size_t i = 0; i < s.rally_points.size(); ++i) {
    const RallyPoint& r = s.rally_points[i];
    if (const int z = fence.breachedBy(Vec2{r.x_m, r.y_m}); z >= 0)
      out.push_back(
          {"/rally_points/" + std::to_string(i),
           "rally point " + std::to_string(r.id) + " lies " + where(fence, z) + ": no route can land there"});
  }
  // The initial route up to the first fault (all of it without one), flown as planned, sampled each second.
  SimulatorOptions o = simulatorOptions(s);
  o.fence_from_s = std::numeric_limits<double>::infinity();
  o.dt_s = 1.0;
  const auto model = std::make_shared<const VehicleModel>(missionVehicle(s), s.home.alt_amsl_m);
  Simulator sim(model, o);
  Trajectory track;
  const InitialFlight flight = flyInitialRoute(sim, s, true, &track);
  for (std::size_t k = 1; k < track.samples.size(); ++k) {
    const TrajectorySample &a = track.samples[k - 1], &b = track.samples[k];
    if (const int z = fence.breachedBy(Segment2{{a.x_m, a.y_m}, {b.x_m, b.y_m}}); z >= 0) {
      out.push_back({"/initial_route",
                     "the initial route crosses " + fence.zones()[static_cast<std::size_t>(z)].path +
                         " at t = " + seconds(a.t_s) + " s, " +
                         (flight.stopped_at_fault ? "before the fault" : "with no fault") +
                         " (the fence holds from the replanning point on: the route is flown as planned)"});
      break;
    }
  }
  return out;
}

}  // namespace pdm
