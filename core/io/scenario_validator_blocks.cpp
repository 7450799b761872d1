// SPDX-License-Identifier: GPL-3.0-or-later
// validate()'s optional blocks (io/scenario_validator_parts.h): battery_health, environment, uncertainty,
// sensors, dm, truth, geofence and rally_points, in the loader's order and under its JSON pointers.
#include <map>

#include "io/json_object_reader.h"
#include "io/scenario_rules.h"
#include "io/scenario_validator_parts.h"
#include "io/waypoint_limits.h"

namespace pdm::validation {
namespace {

namespace rules = scenario_rules;

void validateEnvironment(const Environment& e, IssueList& issues) {
  if (e.wind) {
    checkNumber(e.wind->speed_mps, "/environment/wind/speed_mps", rules::kWindSpeed_mps, issues);
    checkNumber(e.wind->from_deg, "/environment/wind/from_deg", rules::kWindFrom_deg, issues);
  }
  if (e.ambient_temp_c)
    checkNumber(*e.ambient_temp_c, "/environment/ambient_temp_c", rules::kAmbientTemp_c, issues);
}

void sigma(double v, const std::string& path, IssueList& issues) {
  checkNumber(v, path, rules::kSigma, issues);
}

void validateUncertainty(const UncertaintySettings& u, IssueList& issues) {
  const std::string p = "/uncertainty";
  checkInteger(u.samples, p + "/samples", rules::kSamples, issues);
  checkNumber(u.risk, p + "/risk", rules::kRisk, issues);
  sigma(u.initial_state.soc_sigma, p + "/initial_state/soc_sigma", issues);
  sigma(u.initial_state.battery_temp_sigma_c, p + "/initial_state/battery_temp_sigma_c", issues);
  sigma(u.initial_state.motor_temp_sigma_c, p + "/initial_state/motor_temp_sigma_c", issues);
  sigma(u.fault.efficiency_sigma, p + "/fault/efficiency_sigma", issues);
  if (u.fault.growth_per_min_mean)
    checkNumber(*u.fault.growth_per_min_mean, p + "/fault/growth_per_min_mean", rules::kGrowthMean_per_min,
                issues);
  sigma(u.fault.growth_per_min_sigma, p + "/fault/growth_per_min_sigma", issues);
  sigma(u.battery.capacity_rel_sigma, p + "/battery/capacity_rel_sigma", issues);
  sigma(u.battery.resistance_rel_sigma, p + "/battery/resistance_rel_sigma", issues);
  sigma(u.motor.heat_transfer_rel_sigma, p + "/motor/heat_transfer_rel_sigma", issues);
  sigma(u.wind.speed_sigma_mps, p + "/wind/speed_sigma_mps", issues);
  sigma(u.wind.direction_sigma_deg, p + "/wind/direction_sigma_deg", issues);
  sigma(u.wind.gust_sigma_mps, p + "/wind/gust_sigma_mps", issues);
  checkNumber(u.wind.gust_time_constant_s, p + "/wind/gust_time_constant_s", rules::kGustTimeConstant_s,
              issues);
  sigma(u.ambient.temp_sigma_c, p + "/ambient/temp_sigma_c", issues);
  sigma(u.process_noise.soc_per_sqrt_s, p + "/process_noise/soc_per_sqrt_s", issues);
  sigma(u.process_noise.temp_c_per_sqrt_s, p + "/process_noise/temp_c_per_sqrt_s", issues);
}

void validateSensors(const SensorSettings& x, IssueList& issues) {
  checkNumber(x.rate_hz, "/sensors/rate_hz", rules::kSensorRate_hz, issues);
  sigma(x.voltage_sigma_v, "/sensors/voltage_sigma_v", issues);
  sigma(x.current_sigma_a, "/sensors/current_sigma_a", issues);
  sigma(x.temp_sigma_c, "/sensors/temp_sigma_c", issues);
  sigma(x.position_sigma_m, "/sensors/position_sigma_m", issues);
  sigma(x.airspeed_sigma_mps, "/sensors/airspeed_sigma_mps", issues);
}

void validateDm(const DmSettings& d, IssueList& issues) {
  checkNumber(d.latency_s, "/dm/latency_s", rules::kLatency_s, issues);
  const double lo = d.deviation_band[0];
  const double hi = d.deviation_band[1];
  const bool lo_ok = checkNumber(lo, "/dm/deviation_band/0", rules::kBandQuantile, issues);
  const bool hi_ok = checkNumber(hi, "/dm/deviation_band/1", rules::kBandQuantile, issues);
  if (lo_ok && hi_ok && !(lo < hi)) issues.add("/dm/deviation_band", rules::kBandOrder);
  checkInteger(d.deviation_samples, "/dm/deviation_samples", rules::kDeviationSamples, issues);
  checkNumber(d.min_replan_interval_s, "/dm/min_replan_interval_s", rules::kMinReplanInterval_s, issues);
}

void validateTruth(const TruthSettings& t, IssueList& issues) {
  if (t.capacity_rel)
    checkNumber(*t.capacity_rel, "/truth/battery/capacity_rel", rules::kTruthRelative, issues);
  if (t.resistance_rel)
    checkNumber(*t.resistance_rel, "/truth/battery/resistance_rel", rules::kTruthRelative, issues);
  if (t.heat_transfer_rel)
    checkNumber(*t.heat_transfer_rel, "/truth/motor/heat_transfer_rel", rules::kTruthRelative, issues);
}

void validatePolygon(const FencePolygon& polygon, const std::string& path, IssueList& issues) {
  const std::size_t before = issues.size();
  const std::string list_path = path + "/points";
  for (std::size_t i = 0; i < polygon.points.size(); ++i) {
    const std::string point = jsonPointerChild(list_path, i);
    checkNumber(polygon.points[i].x_m, point + "/x_m", kWaypointXYRange_m, issues);
    checkNumber(polygon.points[i].y_m, point + "/y_m", kWaypointXYRange_m, issues);
  }
  if (polygon.points.size() < 3)
    issues.add(list_path, rules::polygonTooFewPoints(polygon.points.size()));
  else if (issues.size() == before && !rules::fencePolygonIsSimple(polygon))
    issues.add(list_path, rules::kPolygonNotSimple);
}

// Returns whether the fence has no issue (the loader then keeps it, for home and the rally points).
bool validateGeofence(const Geofence& fence, IssueList& issues) {
  const std::size_t before = issues.size();
  checkNumber(fence.margin_m, "/geofence/margin_m", rules::kFenceMargin_m, issues);
  for (std::size_t i = 0; i < fence.polygons.size(); ++i)
    validatePolygon(fence.polygons[i], jsonPointerChild("/geofence/polygons", i), issues);
  for (std::size_t i = 0; i < fence.circles.size(); ++i) {
    const FenceCircle& c = fence.circles[i];
    const std::string path = jsonPointerChild("/geofence/circles", i);
    checkNumber(c.x_m, path + "/x_m", kWaypointXYRange_m, issues);
    checkNumber(c.y_m, path + "/y_m", kWaypointXYRange_m, issues);
    checkNumber(c.radius_m, path + "/radius_m", rules::kCircleRadius_m, issues);
  }
  if (issues.size() != before) return false;
  rules::checkHomeInFence(fence, "/geofence", issues);
  return true;
}

void validateRallyPoints(const std::vector<RallyPoint>& points, const std::set<int>& waypoint_ids,
                         const Geofence* fence, IssueList& issues) {
  std::map<int, std::size_t> first_index;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const RallyPoint& p = points[i];
    const std::string path = jsonPointerChild("/rally_points", i);
    RallyPoint kept;  // as the loader keeps it: a value out of range stays at its default
    kept.name = p.name;
    if (checkInteger(p.id, path + "/id", rules::kId, issues)) {
      kept.id = p.id;
      if (waypoint_ids.count(p.id))
        issues.add(path + "/id", rules::rallyIdIsWaypoints(p.id));
      else if (auto [it, fresh] = first_index.emplace(p.id, i); !fresh)
        issues.add(path + "/id", rules::duplicateId(p.id, jsonPointerChild("/rally_points", it->second)));
    }
    if (checkNumber(p.x_m, path + "/x_m", kWaypointXYRange_m, issues)) kept.x_m = p.x_m;
    if (checkNumber(p.y_m, path + "/y_m", kWaypointXYRange_m, issues)) kept.y_m = p.y_m;
    checkNumber(p.z_m, path + "/z_m", kWaypointZRange_m, issues);
    if (fence) rules::checkRallyInFence(*fence, kept, path, issues);
  }
}

}  // namespace

void validateBlocks(const Scenario& s, const std::set<int>& waypoint_ids, IssueList& issues) {
  if (s.battery_health) {
    checkNumber(s.battery_health->capacity_fraction, "/battery_health/capacity_fraction",
                rules::kCapacityFraction, issues);
    checkNumber(s.battery_health->resistance_factor, "/battery_health/resistance_factor",
                rules::kResistanceFactor, issues);
  }
  if (s.environment) validateEnvironment(*s.environment, issues);
  if (s.uncertainty)
    validateUncertainty(*s.uncertainty, issues);
  else if (s.simulation.mode == SimulationMode::Stochastic)
    issues.add("/uncertainty", rules::kUncertaintyRequired);
  if (s.sensors) validateSensors(*s.sensors, issues);
  if (s.dm) validateDm(*s.dm, issues);
  if (s.truth) validateTruth(*s.truth, issues);
  const bool fence_ok = s.geofence && validateGeofence(*s.geofence, issues);
  if (!s.rally_points.empty())
    validateRallyPoints(s.rally_points, waypoint_ids, fence_ok ? &*s.geofence : nullptr, issues);
}

}  // namespace pdm::validation
