// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/scenario_validator.h"

#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "io/json_object_reader.h"
#include "io/kinematic_settings_io.h"
#include "io/scenario_rules.h"
#include "io/scenario_validator_parts.h"
#include "io/waypoint_limits.h"

namespace pdm {
namespace {

namespace rules = scenario_rules;
using validation::checkInteger;
using validation::checkNumber;

struct WaypointIds {
  std::set<int> ids;
  bool complete = true;  // every waypoint has a valid id, so a route id outside `ids` is undefined
};

// Fills `read` with the home the loader keeps: a value out of range is left at its default.
void validateHome(const GeoHome& home, IssueList& issues, GeoHome& read) {
  if (checkNumber(home.lat_deg, "/home/lat_deg", rules::kHomeLat_deg, issues)) read.lat_deg = home.lat_deg;
  if (checkNumber(home.lon_deg, "/home/lon_deg", rules::kHomeLon_deg, issues)) read.lon_deg = home.lon_deg;
  if (checkNumber(home.alt_amsl_m, "/home/alt_amsl_m", rules::kHomeAlt_m, issues))
    read.alt_amsl_m = home.alt_amsl_m;
}

// `read` gets the waypoints as the loader keeps them (an invalid id stays 0), for the kinematic checks.
WaypointIds validateWaypoints(const Scenario& s, bool vehicle_ok, double home_alt_amsl_m, IssueList& issues,
                              Scenario& read) {
  WaypointIds result;
  if (s.waypoints.empty()) issues.add("/waypoints", "must not be empty");
  std::map<int, std::size_t> first_index;
  for (std::size_t i = 0; i < s.waypoints.size(); ++i) {
    const Waypoint& w = s.waypoints[i];
    const std::string path = jsonPointerChild("/waypoints", i);
    Waypoint kept;
    if (checkInteger(w.id, path + "/id", rules::kId, issues)) {
      kept.id = w.id;
      if (auto [it, fresh] = first_index.emplace(w.id, i); !fresh)
        issues.add(path + "/id", rules::duplicateId(w.id, jsonPointerChild("/waypoints", it->second)));
      result.ids.insert(w.id);
    } else {
      result.complete = false;
    }
    checkNumber(w.x_m, path + "/x_m", kWaypointXYRange_m, issues);
    checkNumber(w.y_m, path + "/y_m", kWaypointXYRange_m, issues);
    const bool z_ok = checkNumber(w.z_m, path + "/z_m", kWaypointZRange_m, issues);
    checkNumber(w.reward, path + "/reward", kWaypointRewardRange, issues);
    // A kinematic waypoint is written without airspeed and bank (io/scenario_writer.cpp).
    if (!s.kinematic) {
      const bool airspeed_ok =
          checkNumber(w.airspeed_mps, path + "/airspeed_mps", kWaypointAirspeedRange_mps, issues);
      checkNumber(w.bank_deg, path + "/bank_deg", kWaypointBankRange_deg, issues);
      if (vehicle_ok && z_ok && airspeed_ok)
        rules::checkAirspeed(w, true, s.vehicle, home_alt_amsl_m, path + "/airspeed_mps", issues);
    }
    read.waypoints.push_back(kept);
  }
  if (!s.waypoints.empty() && !first_index.empty() && !first_index.count(1))
    issues.add("/waypoints", rules::kMustContainHome);
  return result;
}

// Returns whether the route is fully valid (so that fault legs can be checked against it); `read` gets the
// valid ids, as the loader keeps them.
bool validateRoute(const Scenario& s, const WaypointIds& defined, IssueList& issues, Scenario& read) {
  const std::size_t before = issues.size();
  const std::vector<int>& route = s.initial_route;
  for (std::size_t i = 0; i < route.size(); ++i) {
    const std::string path = jsonPointerChild("/initial_route", i);
    if (!checkInteger(route[i], path, rules::kId, issues)) continue;
    if (defined.complete && !defined.ids.count(route[i]))
      issues.add(path, rules::undefinedWaypoint(route[i]));
    read.initial_route.push_back(route[i]);
  }
  if (route.size() < 2) {
    issues.add("/initial_route", rules::kRouteTooShort);
  } else {
    if (route.front() != 1) issues.add("/initial_route/0", rules::kRouteStartsAtHome);
    // A kinematic route ends at planning.end_id (rules::checkKinematic).
    if (route.back() != 1 && !s.kinematic)
      issues.add(jsonPointerChild("/initial_route", route.size() - 1), rules::kRouteEndsAtHome);
  }
  return issues.size() == before;
}

void validateOnset(const FaultOnset& o, const std::string& path, const std::set<std::pair<int, int>>* legs,
                   IssueList& issues) {
  if (o.kind == FaultOnset::Kind::Leg) {
    const bool from_ok = checkInteger(o.leg_from, path + "/leg/0", rules::kId, issues);
    const bool to_ok = checkInteger(o.leg_to, path + "/leg/1", rules::kId, issues);
    if (from_ok && to_ok && legs && !legs->count({o.leg_from, o.leg_to}))
      issues.add(path + "/leg", rules::notALeg(o.leg_from, o.leg_to));
    checkNumber(o.fraction, path + "/fraction", rules::kOnsetFraction, issues);
  } else {
    checkNumber(o.time_s, path + "/time_s", rules::kOnsetTime_s, issues);
  }
}

void validateFaults(const Scenario& s, bool route_ok, bool vehicle_ok, const std::vector<int>& read_route,
                    IssueList& issues) {
  std::set<std::pair<int, int>> legs;
  for (std::size_t i = 1; i < read_route.size(); ++i) legs.emplace(read_route[i - 1], read_route[i]);
  const double eta_nominal = vehicle_ok ? s.vehicle.eta_m_nominal : 1.0;
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const MotorFault& f = s.faults[i];
    const std::string path = jsonPointerChild("/faults", i);
    checkInteger(f.motor, path + "/motor", rules::kMotor, issues);
    if (checkNumber(f.efficiency, path + "/efficiency", rules::kFaultEfficiency, issues) &&
        f.efficiency > eta_nominal)
      issues.add(path + "/efficiency", rules::efficiencyAboveNominal(eta_nominal));
    // Written only when not the default (io/scenario_writer.cpp).
    if (f.magnitude != 1.0) checkNumber(f.magnitude, path + "/magnitude", rules::kFaultMagnitude, issues);
    if (f.growth_per_min != 0.0)
      checkNumber(f.growth_per_min, path + "/growth_per_min", rules::kFaultGrowth_per_min, issues);
    validateOnset(f.onset, path + "/onset", route_ok ? &legs : nullptr, issues);
  }
}

void validateSimulationAndPlanning(const Scenario& s, IssueList& issues, Scenario& read) {
  const SimulationSettings& sim = s.simulation;
  checkNumber(sim.dt_s, "/simulation/dt_s", rules::kDt_s, issues);
  checkNumber(sim.tolerance_x_m, "/simulation/tolerance_m/x", rules::kTolerance_m, issues);
  checkNumber(sim.tolerance_y_m, "/simulation/tolerance_m/y", rules::kTolerance_m, issues);
  checkNumber(sim.tolerance_z_m, "/simulation/tolerance_m/z", rules::kTolerance_m, issues);
  checkNumber(s.objective.reward, "/planning/objective/reward", rules::kObjectiveWeight, issues);
  checkNumber(s.objective.health_cost, "/planning/objective/health_cost", rules::kObjectiveWeight, issues);
  checkNumber(s.objective.energy_cost, "/planning/objective/energy_cost", rules::kObjectiveWeight, issues);
  if (!s.kinematic) return;
  const KinematicSettings& k = *s.kinematic;
  read.kinematic = KinematicSettings{};
  const std::size_t n = s.waypoints.size();
  if (k.distance == DistanceKind::Matrix) {
    const std::size_t rows = n == 0 ? k.matrix.size() : k.matrix.size() / n;
    if (k.matrix.size() != n * n) {
      issues.add("/planning/distance/matrix",
                 "must have one row per waypoint (" + std::to_string(n) + "), found " + std::to_string(rows));
    } else {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
          checkNumber(k.matrix[i * n + j],
                      "/planning/distance/matrix/" + std::to_string(i) + "/" + std::to_string(j),
                      rules::kDistance_m, issues);
    }
  }
  checkNumber(k.budget, "/planning/budget", rules::kBudget, issues);
  if (checkInteger(k.end_id, "/planning/end_id", rules::kId, issues)) read.kinematic->end_id = k.end_id;
}

// Extensions are written back as top-level keys: one not starting with "x-" (set by code) is refused.
void validateExtensions(const Scenario& s, IssueList& issues) {
  for (const auto& [key, text] : s.extensions)
    if (key.rfind("x-", 0) != 0)
      issues.add(jsonPointerChild("", key), "unknown key (only keys starting with \"x-\" may be added)");
}

}  // namespace

std::vector<LoadIssue> validate(const Scenario& s) {
  IssueList issues;
  Scenario read;  // what the loader would keep of `s` where a later rule depends on it
  read.waypoints.clear();
  read.simulation.mode = s.simulation.mode;
  read.faults = s.faults;
  const bool vehicle_ok = !s.kinematic && validation::validateVehicle(s.vehicle, issues);
  validateHome(s.home, issues, read.home);
  const WaypointIds ids = validateWaypoints(s, vehicle_ok, read.home.alt_amsl_m, issues, read);
  const bool route_ok = validateRoute(s, ids, issues, read);
  validateFaults(s, route_ok, vehicle_ok, read.initial_route, issues);
  validateSimulationAndPlanning(s, issues, read);
  validation::validateBlocks(s, ids.ids, issues);
  rules::KinematicBlocks present;
  present.planning = true;  // always written
  present.uncertainty = s.uncertainty.has_value();
  present.environment = s.environment.has_value();
  present.sensors = s.sensors.has_value();
  present.dm = s.dm.has_value();
  present.truth = s.truth.has_value();
  present.battery_health = s.battery_health.has_value();
  present.geofence = s.geofence.has_value();
  present.rally_points = !s.rally_points.empty();
  rules::checkKinematic(read, present, issues);
  validateExtensions(s, issues);
  return issues.take();
}

}  // namespace pdm
