// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The leg-by-leg summary of a simulated flight (the station's leg table, `pdm simulate --legs`): per leg the
// waypoint left and the target, the time flown, the energy the pack gave up, the state of charge and the
// hottest motor housing at arrival, and the leg's own margin. Built from the legs the flight functions log
// (mission/flown_leg.h). Plain data; pure functions, thread-safe.
#include <optional>
#include <vector>

#include "mission/flown_leg.h"
#include "model/vehicle_model.h"

namespace pdm {

struct LegRow {
  std::optional<int> from_id;  // nullopt: the leg began where the flight began, not at a waypoint (the fault)
  int to_id = 0;
  double duration_s = 0.0;  // start of the leg to arrival (or to the failure)
  // Drop of the pack's stored energy over the leg (model/battery_energy.h): terminal energy plus the pack's
  // own resistive heat. A state function: the rows add up to routeEnergyWh of the whole flight.
  double energy_wh = 0.0;
  FailureReason failure = FailureReason::None;  // the leg did not arrive
  std::optional<double> soc_arrival;            // in [0, 1]; nullopt when the leg failed
  std::optional<double> motor_temp_arrival_c;   // the hotter motor's housing; nullopt when the leg failed
  double margin = 1.0;                          // min over the leg of min(h_e, h_h) (FlownLeg::margin)
  double end_t_s = 0.0;                         // mission time at arrival (or failure)
  [[nodiscard]] bool arrived() const { return failure == FailureReason::None; }
};

// One row per leg, in order. The first leg's from_id 0 becomes nullopt unless `first_from_id` names the
// waypoint it left (home, when the flight began at take-off).
[[nodiscard]] std::vector<LegRow> legTable(const VehicleModel& model, const std::vector<FlownLeg>& legs,
                                           std::optional<int> first_from_id = std::nullopt);
// The energy the pack gave up between two states of one flight (Wh).
[[nodiscard]] double energyUsedWh(const VehicleModel& model, const VehicleState& from,
                                  const VehicleState& to);

}  // namespace pdm
