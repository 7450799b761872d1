// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The world of one mission (docs/formats.md#scenario-files-pdm-scenario-version-1): vehicle, home anchor,
// waypoints, initial route, faults, simulation and planning settings. A plain value type; io/scenario_io
// reads and writes it.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mission/battery_health.h"
#include "mission/environment.h"
#include "mission/geofence.h"
#include "mission/kinematic_settings.h"
#include "mission/loop_settings.h"
#include "mission/motor_fault.h"
#include "mission/rally_point.h"
#include "mission/uncertainty_settings.h"
#include "model/vehicle_params.h"
#include "sim/waypoint.h"

namespace pdm {

struct GeoHome {
  double lat_deg = 37.0860;
  double lon_deg = -76.3810;
  double alt_amsl_m = 3.0;
  bool operator==(const GeoHome&) const = default;
};

// How a scenario is planned: stochastic means risk-aware by default (the uncertainty block says what is
// uncertain). Files and the public API spell it "deterministic" / "stochastic".
enum class SimulationMode { Deterministic, Stochastic };

[[nodiscard]] constexpr std::string_view simulationModeName(SimulationMode mode) {
  return mode == SimulationMode::Stochastic ? "stochastic" : "deterministic";
}
// The mode a file names; nullopt for any other word.
[[nodiscard]] constexpr std::optional<SimulationMode> simulationModeFromName(std::string_view name) {
  if (name == "deterministic") return SimulationMode::Deterministic;
  if (name == "stochastic") return SimulationMode::Stochastic;
  return std::nullopt;
}

struct SimulationSettings {
  SimulationMode mode = SimulationMode::Deterministic;
  double dt_s = 5.0;            // output interval and largest internal step
  double tolerance_x_m = 50.0;  // a waypoint is reached within these (paper Section 4)
  double tolerance_y_m = 50.0;
  double tolerance_z_m = 20.0;
  unsigned long long seed = 1;
  bool operator==(const SimulationSettings&) const = default;
};

struct Objective {
  double reward = 1.0;       // Theta of PF: weight of R
  double health_cost = 0.0;  // weight of -C_h
  double energy_cost = 0.0;  // weight of -C_e
  bool operator==(const Objective&) const = default;
};

struct Scenario {
  std::string name;
  // How the file named the vehicle: a bundled name or a path relative to the scenario file; empty when the
  // vehicle was given inline. `vehicle` is always the resolved parameters.
  std::string vehicle_ref = "edge540";
  VehicleParams vehicle;
  GeoHome home;
  std::vector<Waypoint> waypoints;
  std::vector<int> initial_route;
  std::vector<MotorFault> faults;
  SimulationSettings simulation;
  Objective objective;
  // The optional blocks of docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys; absent =
  // today's behaviour.
  std::optional<Environment> environment;
  std::optional<UncertaintySettings> uncertainty;
  std::optional<SensorSettings> sensors;
  std::optional<DmSettings> dm;
  std::optional<TruthSettings> truth;  // the hidden values a flight's truth fixes (mission loop only)
  // Set when "vehicle" is "kinematic"
  // (docs/formats.md#the-kinematic-vehicle-and-the-orienteering-literatures-files): a point on straight legs
  // instead of the physics; `vehicle` then holds defaults that nothing uses.
  std::optional<KinematicSettings> kinematic;
  std::optional<BatteryHealth> battery_health;  // the pack's health (docs/battery.md); absent: as built
  // docs/formats.md#geofences-and-rally-points-geofence-rally_points: the zones the track keeps to after the
  // replanning point, and the alternate landing sites a route may end at (absent = today's behaviour).
  std::optional<Geofence> geofence;
  std::vector<RallyPoint> rally_points;
  // "x-..." keys of the file, kept verbatim (serialised JSON) so a save does not lose them.
  std::map<std::string, std::string> extensions;

  [[nodiscard]] const Waypoint* findWaypoint(int id) const {
    for (const auto& w : waypoints)
      if (w.id == id) return &w;
    return nullptr;
  }
  // Where every route ends: home, or planning.end_id of a kinematic vehicle.
  [[nodiscard]] int endId() const { return kinematic ? kinematic->end_id : 1; }
  [[nodiscard]] const RallyPoint* findRallyPoint(int id) const {
    for (const auto& r : rally_points)
      if (r.id == id) return &r;
    return nullptr;
  }
  bool operator==(const Scenario&) const = default;
};

}  // namespace pdm
