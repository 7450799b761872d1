// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One hypothesis of the belief filter (docs/mission_loop.md#dx-detection-isolation-belief): the continuous state (the battery
// circuit's charges, the pack and motor temperatures), the vehicle it assumes (capacity, resistance and
// cooling factors, ambient: a prior draw, refined by the filter) and the diagnosed fault's magnitude,
// surviving efficiency and growth. Its model is shared, immutable, between copies. Plain data.
#include <cstddef>
#include <memory>

#include "model/battery_model.h"
#include "model/propulsion.h"
#include "model/vehicle_model.h"

namespace pdm {

struct BeliefParameters {
  double capacity_scale = 1.0;
  double resistance_scale = 1.0;
  double heat_transfer_scale = 1.0;
  double ambient_c = 20.0;
  bool operator==(const BeliefParameters&) const = default;
};

struct BeliefParticle {
  BatteryState battery;
  double motor1_temp_k = 0.0;
  double motor2_temp_k = 0.0;
  BeliefParameters params;
  std::shared_ptr<const VehicleModel> model;  // built from `params`
  // The diagnosed fault (DX isolates the motor for the whole filter); magnitude 0: the healthy vehicle.
  double magnitude = 0.0;
  double efficiency = 0.0;
  double growth_per_s = 0.0;
  std::size_t origin = 0;  // the prior draw it descends from

  [[nodiscard]] double soc() const { return model->battery().soc(battery.q_b); }
  // The drive this particle assumes with motor `failed_motor` diagnosed (0: none).
  [[nodiscard]] DriveConfig drive(int failed_motor) const {
    const VehicleParams& v = model->params();
    if (failed_motor == 0 || magnitude <= 0.0) return DriveConfig::healthy(v);
    return DriveConfig::withMotorFault(v, failed_motor, efficiency, magnitude);
  }
};

}  // namespace pdm
