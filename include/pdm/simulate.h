// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One predicted flight (`pdm simulate`): the scenario's initial route from take-off with its faults, or a
// route flown from the replanning start (the fault's onset). The report carries the keys of
// `simulate --json` and the recorded trajectory with the columns of `simulate --csv`. A pure function of
// its request. Units: SI, temperatures in degrees C as named.
#include <optional>
#include <string>
#include <vector>

#include "pdm/export.h"
#include "pdm/scenario.h"
#include "pdm/values.h"

namespace pdm::api {

struct SimulateRequest {
  Scenario scenario;
  // Ids to fly after the fault, ending at home (1); empty: the initial route from take-off.
  std::vector<int> route;
};

struct FlightEvent {
  std::string type;  // "fault_onset", "waypoint_reached" or "failure"
  double t_s = 0.0;
  int id = 0;          // the waypoint (waypoint_reached), the motor (fault_onset)
  std::string reason;  // failure: its reason
};

// The pack flown (docs/battery.md): its capacity after the scenario's battery_health and the factors applied.
struct PackFlown {
  double capacity_ah = 0.0;  // the pack's qMax after its health
  double capacity_fraction = 1.0;
  double resistance_factor = 1.0;
  std::string cell;  // the vehicle's fitted cell file, or "bundled"
};

struct Flight {
  std::string status;  // "ok" or "failed"
  std::optional<std::string>
      failure;  // its reason: motor_temperature, battery_temperature, end_of_discharge, ...
  std::optional<double> failure_t_s;
  double reward = 0.0;  // the whole mission's
  std::vector<int> visited;
  double duration_s = 0.0;
  double max_motor_temp_c = 0.0;
  double soc_end = 0.0;
  double energy_index_end = 0.0, health_index_end = 0.0;
  double margin = 0.0;     // min of min(h_e, h_h) after the fault (the whole flight for the initial route)
  double energy_wh = 0.0;  // used over that span
  PointOfNoReturn point_of_no_return;
  PackFlown battery;
  std::vector<FlightEvent> events;  // in time order
  Table trajectory;                 // the columns of `simulate --csv`: t_s, x_m, ..., segment
  Table legs;                       // one row per leg: from, to, duration_s, energy_wh, soc_arrival, ...
};

// Throws pdm::ConfigurationError (where(): "route") for a route that names an unknown waypoint or does not
// end at home. A failed flight is an outcome (status "failed").
[[nodiscard]] PDM_API Flight simulate(const SimulateRequest& request);

// The JSON object of `pdm simulate --json`.
[[nodiscard]] PDM_API std::string toJson(const Flight& flight, int indent = 2);

}  // namespace pdm::api
