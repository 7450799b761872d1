// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What one sample's flight of a route came to (docs/uncertainty.md section 4): failure and its time, the mission
// reward (0 unless it gets home: a mission counts only at home), the reward collected either way, and the
// end values; a failed sample keeps its values at the failure. Plain data.
#include "mission/mission_flight.h"
#include "model/vehicle_model.h"

namespace pdm {

struct SampleOutcome {
  FailureReason failure = FailureReason::None;
  double failure_time_s = 0.0;
  double reward = 0.0;
  double reward_collected = 0.0;
  double soc_end = 0.0;
  double max_motor_temp_c = 0.0;
  double duration_s = 0.0;
  double energy_index_end = 0.0;
  double health_index_end = 0.0;
  double margin = 0.0;  // min over the flight from the sample's start of min(h_e, h_h)
  double end_x_m = 0.0, end_y_m = 0.0;  // where it ended (the failure position when it failed)
  [[nodiscard]] bool failed() const { return failure != FailureReason::None; }
};

[[nodiscard]] SampleOutcome sampleOutcome(const VehicleModel& model, const RouteOutcome& flight);

}  // namespace pdm
