// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/scenario_writer.h"

#include "io/fence_blocks_writer.h"
#include "io/json_pretty_writer.h"
#include "io/kinematic_settings_io.h"
#include "io/mission_blocks_writer.h"
#include "io/scenario_io.h"
#include "io/vehicle_io.h"

namespace pdm {
namespace {

using J = nlohmann::ordered_json;

// A kinematic waypoint is a point with a reward: the aircraft's airspeed and bank mean nothing there.
J waypointJson(const Waypoint& w, bool kinematic) {
  J j = J::object();
  j["id"] = w.id;
  if (!w.name.empty()) j["name"] = w.name;
  j["x_m"] = jsonNumber(w.x_m);
  j["y_m"] = jsonNumber(w.y_m);
  j["z_m"] = jsonNumber(w.z_m);
  if (!kinematic) {
    j["airspeed_mps"] = jsonNumber(w.airspeed_mps);
    j["bank_deg"] = jsonNumber(w.bank_deg);
  }
  j["reward"] = jsonNumber(w.reward);
  return j;
}

J faultJson(const MotorFault& f) {
  J onset = J::object();
  if (f.onset.kind == FaultOnset::Kind::Leg) {
    onset["leg"] = J::array({f.onset.leg_from, f.onset.leg_to});
    onset["fraction"] = jsonNumber(f.onset.fraction);
  } else {
    onset["time_s"] = jsonNumber(f.onset.time_s);
  }
  J j = J::object();
  j["type"] = "motor_failure";
  j["motor"] = f.motor;
  j["efficiency"] = jsonNumber(f.efficiency);
  if (f.magnitude != 1.0) j["magnitude"] = jsonNumber(f.magnitude);  // 1 (the default) as in docs/formats.md
  if (f.growth_per_min != 0.0) j["growth_per_min"] = jsonNumber(f.growth_per_min);
  j["onset"] = std::move(onset);
  return j;
}

J simulationJson(const SimulationSettings& sim) {
  J j = J::object();
  j["mode"] = std::string(simulationModeName(sim.mode));
  j["dt_s"] = jsonNumber(sim.dt_s);
  j["tolerance_m"] = {{"x", jsonNumber(sim.tolerance_x_m)},
                      {"y", jsonNumber(sim.tolerance_y_m)},
                      {"z", jsonNumber(sim.tolerance_z_m)}};
  j["seed"] = sim.seed;
  return j;
}

// An extension is kept as serialised JSON; text that is not JSON (set by code) is written as a string.
J extensionJson(const std::string& text) {
  J j = J::parse(text, nullptr, false);
  return j.is_discarded() ? J(text) : j;
}

}  // namespace

nlohmann::ordered_json scenarioToJson(const Scenario& s) {
  J j = J::object();
  j["fileType"] = "pdm-scenario";
  j["version"] = kScenarioFormatVersion;
  j["name"] = s.name;
  j["vehicle"] = s.kinematic             ? J(kKinematicVehicleName)
                 : s.vehicle_ref.empty() ? vehicleToJson(s.vehicle, false)
                                         : J(s.vehicle_ref);
  j["home"] = {{"lat_deg", jsonNumber(s.home.lat_deg)},
               {"lon_deg", jsonNumber(s.home.lon_deg)},
               {"alt_amsl_m", jsonNumber(s.home.alt_amsl_m)}};
  J waypoints = J::array();
  for (const auto& w : s.waypoints) waypoints.push_back(waypointJson(w, s.kinematic.has_value()));
  j["waypoints"] = std::move(waypoints);
  j["initial_route"] = s.initial_route;
  J faults = J::array();
  for (const auto& f : s.faults) faults.push_back(faultJson(f));
  j["faults"] = std::move(faults);
  j["simulation"] = simulationJson(s.simulation);
  j["planning"] = {{"objective",
                    {{"reward", jsonNumber(s.objective.reward)},
                     {"health_cost", jsonNumber(s.objective.health_cost)},
                     {"energy_cost", jsonNumber(s.objective.energy_cost)}}}};
  if (s.kinematic) addKinematicPlanningJson(*s.kinematic, s.waypoints.size(), j["planning"]);
  if (s.battery_health)
    j["battery_health"] = {{"capacity_fraction", jsonNumber(s.battery_health->capacity_fraction)},
                           {"resistance_factor", jsonNumber(s.battery_health->resistance_factor)}};
  if (s.environment) j["environment"] = environmentJson(*s.environment);
  if (s.uncertainty) j["uncertainty"] = uncertaintyJson(*s.uncertainty);
  if (s.sensors) j["sensors"] = sensorsJson(*s.sensors);
  if (s.dm) j["dm"] = dmJson(*s.dm);
  if (s.truth) j["truth"] = truthJson(*s.truth);
  if (s.geofence) j["geofence"] = geofenceJson(*s.geofence);
  if (!s.rally_points.empty()) j["rally_points"] = rallyPointsJson(s.rally_points);
  for (const auto& [key, text] : s.extensions) j[key] = extensionJson(text);
  return j;
}

}  // namespace pdm
