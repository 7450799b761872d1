// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the truth vehicle really is at one telemetry instant (the rehearsal's hidden side): its recorded
// trajectory sample and the drive in force (how the pack current splits between the motors, the drive's
// efficiency). The sensor model turns it into a TelemetrySample; the estimation errors are measured against
// it. Plain data.
#include "model/propulsion.h"
#include "sim/trajectory.h"

namespace pdm {

struct TruthSample {
  long index = 0;  // on the telemetry grid: t = index / rate_hz
  TrajectorySample state;
  DriveConfig drive;
  double fault_magnitude = 0.0;   // of the fault in force (0: healthy)
  double fault_efficiency = 0.0;  // its surviving efficiency when fully developed (0: none)
  [[nodiscard]] double motor1CurrentA() const { return drive.motor1_share * state.current_a; }
  [[nodiscard]] double motor2CurrentA() const { return drive.motor2_share * state.current_a; }
};

// What happens to the truth vehicle, in time order (logged by the flight runner; DX and DM never see it).
struct TruthEvent {
  enum class Type { FaultOnset, WaypointReached, Landed, Failure };
  Type type = Type::WaypointReached;
  double t_s = 0.0;
  int id = 0;                                  // waypoint id (WaypointReached), motor (FaultOnset)
  FailureReason reason = FailureReason::None;  // Failure
  double efficiency = 0.0;                     // FaultOnset: the descriptor's surviving efficiency
  double magnitude = 0.0;                      // FaultOnset: its magnitude at onset
  double growth_per_min = 0.0;                 // FaultOnset
};

}  // namespace pdm
