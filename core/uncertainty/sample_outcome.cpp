// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/sample_outcome.h"

#include "sim/state_indices.h"

namespace pdm {

SampleOutcome sampleOutcome(const VehicleModel& model, const RouteOutcome& flight) {
  const VehicleState& e = flight.end;
  SampleOutcome o;
  o.failure = flight.failure;
  o.failure_time_s = flight.failure_time_s;
  o.reward_collected = e.reward;
  o.reward = flight.ok() ? e.reward : 0.0;
  o.soc_end = model.battery().soc(e.battery.q_b);
  o.max_motor_temp_c = e.max_motor_temp_k - kCelsiusToKelvin;
  o.duration_s = e.t_s;
  o.energy_index_end = energyIndex(model, e);
  o.health_index_end = healthIndex(model, e);
  o.margin = e.min_margin;
  o.end_x_m = e.x_m;
  o.end_y_m = e.y_m;
  return o;
}

}  // namespace pdm
