// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The predicted state of the vehicle at one instant: the continuous state integrated by the simulator and
// the discrete state (drive configuration after faults, waypoints reached, reward collected). A value type.
#include <algorithm>
#include <array>
#include <vector>

#include "model/battery_model.h"
#include "model/propulsion.h"
#include "sim/segment_kinematics.h"

namespace pdm {

// Layout of the state vector handed to the integrator: the battery circuit and the temperatures. Position,
// heading and airspeed are closed-form within a segment (sim/segment_kinematics.h).
enum StateIndex : int { kQb = 0, kQcp, kQcs, kBatteryTemp, kMotor1Temp, kMotor2Temp, kStateSize };

struct VehicleState {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double heading_rad = 0.0;       // direction of flight, from east counter-clockwise (math convention)
  double airspeed_mps = 0.0;
  BatteryState battery;
  double motor1_temp_k = 0.0;
  double motor2_temp_k = 0.0;
  DriveConfig drive;
  std::vector<int> visited;       // distinct waypoint ids reached, in order of first arrival
  double reward = 0.0;            // sum of the rewards of `visited`
  double max_motor_temp_k = 0.0;  // highest housing temperature so far
  // Running minimum of min(h_e, h_h) (docs/simulator.md#indices-failure-reward) since the flight began or since the replanning
  // start reset it: the route's safety margin (docs/formats.md#command-line, `margin`). Updated by the simulator.
  double min_margin = 1.0;

  [[nodiscard]] std::array<double, kStateSize> toArray() const {
    return {battery.q_b, battery.q_cp, battery.q_cs, battery.temp_k, motor1_temp_k, motor2_temp_k};
  }
  void setContinuous(const double* y) {
    battery = {y[kQb], y[kQcp], y[kQcs], y[kBatteryTemp]};
    motor1_temp_k = y[kMotor1Temp];
    motor2_temp_k = y[kMotor2Temp];
    max_motor_temp_k = std::max({max_motor_temp_k, motor1_temp_k, motor2_temp_k});
  }
  [[nodiscard]] Kinematics kinematics() const { return {x_m, y_m, z_m, heading_rad, airspeed_mps}; }
  void setKinematics(const Kinematics& k) {
    x_m = k.x_m;
    y_m = k.y_m;
    z_m = k.z_m;
    heading_rad = k.heading_rad;
    airspeed_mps = k.airspeed_mps;
  }
  [[nodiscard]] bool hasVisited(int id) const { return std::find(visited.begin(), visited.end(), id) != visited.end(); }
};

}  // namespace pdm
