// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/propulsion.h"

#include <algorithm>

namespace pdm {

DriveConfig DriveConfig::withMotorFault(const VehicleParams& v, int failed_motor, double efficiency,
                                        double magnitude) {
  const double m = std::clamp(magnitude, 0.0, 1.0);
  return withSurvivor(failed_motor, v.eta_m_nominal - m * (v.eta_m_nominal - efficiency), m);
}

DriveConfig DriveConfig::withSurvivor(int failed_motor, double eta, double loss) {
  const double m = std::clamp(loss, 0.0, 1.0);
  DriveConfig d;
  d.efficiency = eta;
  // The failed motor's current fades with the magnitude; its rotor is then dragged by the survivor.
  const double failed_share = 0.5 * (1.0 - m);
  d.motor1_share = failed_motor == 1 ? failed_share : 1.0 - failed_share;
  d.motor2_share = failed_motor == 2 ? failed_share : 1.0 - failed_share;
  d.power_capacity = 2.0 - m;
  return d;
}

double Propulsion::propellerEfficiency(double airspeed_mps) const {
  const double r = airspeed_mps / vehicle_->cruise_speed_mps;
  return std::max(0.0, vehicle_->eta_p_max * (-(r * r) + 2.0 * r));
}

double Propulsion::maxThrust(double airspeed_mps, const DriveConfig& drive) const {
  const double eta_p = propellerEfficiency(airspeed_mps);
  return eta_p * drive.efficiency * drive.power_capacity * vehicle_->motor_max_power_w / airspeed_mps;
}

PowerDemand Propulsion::demand(double thrust_n, double airspeed_mps, const DriveConfig& drive) const {
  PowerDemand d;
  d.thrust_n = std::max(0.0, thrust_n);
  d.eta_p = propellerEfficiency(airspeed_mps);
  d.shaft_power_w = d.eta_p > 0.0 ? d.thrust_n * airspeed_mps / d.eta_p : 0.0;
  d.electrical_power_w = d.shaft_power_w / (drive.efficiency * vehicle_->eta_t);
  d.max_thrust_n = maxThrust(airspeed_mps, drive);
  return d;
}

}  // namespace pdm
