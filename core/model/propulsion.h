// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Power and current of the two-motor drive (paper eqs 15-18, Section 8's motor fault). Both motors sit on
// one shaft with their own controllers, electrically in parallel on the pack. A fault on one motor moves
// its share of the shaft power to the other, which then works at the reduced efficiency of the fault
// (the paper's eta_m1: 0.85 -> 0.4). Immutable; safe to share between threads.
#include "model/vehicle_params.h"

namespace pdm {

// How the shaft power is produced right now. Healthy: each motor half, at eta_m_nominal.
struct DriveConfig {
  double efficiency = 0.85;      // eta_m of the drive as a whole
  double motor1_share = 0.5;     // fraction of the pack current through motor 1
  double motor2_share = 0.5;
  double power_capacity = 2.0;   // in units of one motor's maximum power

  static DriveConfig healthy(const VehicleParams& v) { return {v.eta_m_nominal, 0.5, 0.5, 2.0}; }
  // Motor `failed_motor` (1 or 2) loses power with `magnitude` in [0, 1]; the survivor's efficiency when the
  // fault is fully developed is `efficiency`, interpolated: eta = eta_nominal - magnitude (eta_nominal - e).
  static DriveConfig withMotorFault(const VehicleParams& v, int failed_motor, double efficiency, double magnitude);
  // Motor `failed_motor` has lost the share `loss` in [0, 1] of its power and the drive works at `eta`.
  static DriveConfig withSurvivor(int failed_motor, double eta, double loss);
  // Both motors failed: nothing drives the shaft (no thrust at all); `eta` only prices a current of zero.
  static DriveConfig noDrive(double eta) { return {eta, 0.5, 0.5, 0.0}; }
  bool operator==(const DriveConfig&) const = default;
};

struct PowerDemand {
  double thrust_n = 0.0;
  double eta_p = 0.0;
  double shaft_power_w = 0.0;       // P = T v / eta_p (eq 15)
  double electrical_power_w = 0.0;  // drawn from the pack: P / (eta_m eta_t) (eq 17 times E)
  double max_thrust_n = 0.0;        // eta_p eta_m P_max,working / v
};

class Propulsion {
 public:
  explicit Propulsion(const VehicleParams& vehicle) : vehicle_(&vehicle) {}

  // eq 18: eta_p = eta_p,max (-(v/v_c)^2 + 2 v/v_c); 0 outside (0, 2 v_c).
  [[nodiscard]] double propellerEfficiency(double airspeed_mps) const;
  [[nodiscard]] PowerDemand demand(double thrust_n, double airspeed_mps, const DriveConfig& drive) const;
  [[nodiscard]] double maxThrust(double airspeed_mps, const DriveConfig& drive) const;

 private:
  const VehicleParams* vehicle_;
};

}  // namespace pdm
