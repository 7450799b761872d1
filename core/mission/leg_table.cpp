// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/leg_table.h"

#include <algorithm>

#include "model/battery_energy.h"

namespace pdm {

double energyUsedWh(const VehicleModel& model, const VehicleState& from, const VehicleState& to) {
  return (storedEnergyJ(model.battery(), from.battery) - storedEnergyJ(model.battery(), to.battery)) /
         kJoulesPerWattHour;
}

std::vector<LegRow> legTable(const VehicleModel& model, const std::vector<FlownLeg>& legs,
                             std::optional<int> first_from_id) {
  std::vector<LegRow> rows;
  rows.reserve(legs.size());
  for (const FlownLeg& leg : legs) {
    LegRow r;
    if (leg.from_id != 0)
      r.from_id = leg.from_id;
    else if (rows.empty())
      r.from_id = first_from_id;
    r.to_id = leg.target.id;
    r.duration_s = leg.end.t_s - leg.start.t_s;
    r.energy_wh = energyUsedWh(model, leg.start, leg.end);
    r.failure = leg.failure;
    if (leg.arrived()) {
      r.soc_arrival = model.battery().soc(leg.end.battery.q_b);
      r.motor_temp_arrival_c = std::max(leg.end.motor1_temp_k, leg.end.motor2_temp_k) - kCelsiusToKelvin;
    }
    r.margin = leg.margin;
    r.end_t_s = leg.end.t_s;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace pdm
