// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The right-hand side integrated (by CVODE or RODAS3) within one flight segment: the current drawn for the
// segment's thrust (eq 17) through the present drive configuration, the battery circuit, and the motor
// housing temperatures (eq 21). Event functions: each motor at its limit, end of discharge (voltage and
// charge), battery temperature limit, and passing the target waypoint at the end of the last straight. One
// instance per simulator (not thread-safe); borrows the vehicle model.
#include <limits>

#include "model/vehicle_model.h"
#include "sim/disturbance_path.h"
#include "sim/flight_segment.h"
#include "sim/noise_offset.h"
#include "sim/ode_system.h"
#include "sim/track_progress.h"
#include "sim/vehicle_state.h"

namespace pdm {

enum RootIndex : int {
  kRootMotor1 = 0,
  kRootMotor2,
  kRootVoltage,
  kRootCharge,
  kRootBatteryTemp,
  kRootTarget,
  kRootCount
};

struct FlightOutputs {
  double lift_n = 0.0, drag_n = 0.0, thrust_n = 0.0;
  double current_a = 0.0, voltage_v = 0.0, soc = 0.0;
  double electrical_power_w = 0.0;
};

class FlightDynamics : public OdeSystem {
 public:
  explicit FlightDynamics(const VehicleModel& model);

  // Selects the segment and drive; the target is the waypoint the last straight ends at.
  void setSegment(const FlightSegment& segment, const DriveConfig& drive, double segment_start_s);
  void setDrive(const DriveConfig& drive);
  // Watch for the target: it is passed when the along-track distance flown reaches `length_m` (on the
  // ground track of `track` when given, else along the air path at the segment's speed).
  void setTarget(bool active, double length_m, const TrackProgress* track = nullptr);
  // Process noise of the present 1 s cell (random-walk rates of SoC and temperatures); zero by default.
  void setNoise(const DisturbanceCell& cell, bool active) {
    noise_ = cell;
    has_noise_ = active;
  }
  // Or the noise in closed form: the integrated state is then u = y - Z(t) (sim/noise_offset.h), and the
  // right-hand side and events are those of y = u + Z(t). Borrowed; nullptr or inactive: none.
  void setNoiseOffset(NoiseOffset* offset) { offset_ = offset; }
  [[nodiscard]] double airspeedAt(double t_s) const {
    return segment_.start_speed_mps + segment_.accel_mps2 * (t_s - segment_start_s_);
  }

  [[nodiscard]] int size() const override { return kStateSize; }
  [[nodiscard]] int rootCount() const override { return kRootCount; }
  void derivatives(double t, const double* y, double* ydot) override;
  void roots(double t, const double* y, double* g) override;

  // Forces, current and battery outputs at a state (for recording).
  [[nodiscard]] FlightOutputs outputs(double t_s, const double* y) const;

 private:
  [[nodiscard]] double thrustAt(double airspeed_mps) const;
  void refreshPower();

  const VehicleModel& model_;
  FlightSegment segment_;
  DriveConfig drive_;
  double segment_start_s_ = 0.0;
  double constant_power_w_ = 0.0;           // electrical power of a constant-speed segment
  double constant_transfer_w_per_k_ = 0.0;  // the housing's h(v) on a constant-speed segment
  // On an accelerating segment, the power and h(v) of the last time asked for: an integrator evaluates
  // several right-hand sides at one time (a Jacobian by differences), and both are pure functions of it.
  // NaN: nothing cached (it equals no time).
  double accel_time_s_ = std::numeric_limits<double>::quiet_NaN();
  double accel_power_w_ = 0.0, accel_transfer_w_per_k_ = 0.0;
  double motor_limit_k_ = 0.0;
  double battery_limit_k_ = 0.0;
  bool target_active_ = false;
  double target_length_m_ = 0.0;
  const TrackProgress* track_ = nullptr;
  DisturbanceCell noise_;
  bool has_noise_ = false;
  NoiseOffset* offset_ = nullptr;
  // y = u + Z(t) into `buffer` when the noise is in closed form, else u itself.
  const double* shifted(double t, const double* u, double* buffer) const;
};

}  // namespace pdm
