// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The recorded prediction of a flight: one sample per output interval and at every event, plus the events
// themselves (fault onset, waypoint reached, failure). Plain data for plots and CSV.
#include <vector>

#include "sim/failure_reason.h"

namespace pdm {

struct TrajectorySample {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double airspeed_mps = 0.0;
  double heading_deg = 0.0;     // navigation convention: from north, clockwise
  double gamma_deg = 0.0;
  double bank_deg = 0.0;
  double lift_n = 0.0, drag_n = 0.0, thrust_n = 0.0;
  double current_a = 0.0, voltage_v = 0.0, soc = 0.0;
  double battery_temp_c = 0.0, motor1_temp_c = 0.0, motor2_temp_c = 0.0;
  double energy_index = 0.0, health_index = 0.0;
  int segment = 0;              // running number of the flight segment
};

struct TrajectoryEvent {
  enum class Type { FaultOnset, WaypointReached, Failure };
  Type type = Type::WaypointReached;
  double t_s = 0.0;
  int id = 0;                   // waypoint id (WaypointReached), motor (FaultOnset)
  FailureReason reason = FailureReason::None;
};

struct Trajectory {
  std::vector<TrajectorySample> samples;
  std::vector<TrajectoryEvent> events;
};

}  // namespace pdm
