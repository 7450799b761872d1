// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Why a predicted flight fails (docs/simulator.md#indices-failure-reward); the names are the contract of docs/formats.md#command-line.
#include <string_view>

namespace pdm {

enum class FailureReason {
  None,
  MotorTemperature,    // a motor housing reached its limit (70 C)
  BatteryTemperature,  // the pack reached its temperature limit
  EndOfDischarge,      // terminal voltage below VEOD or no charge left
  Stall,               // a segment would be flown below stall speed
  Thrust,              // the thrust required exceeds what the working motors can give
  NotHome,             // the route does not end at home or a waypoint was missed
  Wind,                // the wind leaves an along-track ground speed <= 1 m/s: the leg cannot be flown
  Integration,         // the integrator could not continue (reported, never expected)
  Geofence,            // the track would leave an inclusion zone or enter an exclusion zone (by the margin)
};

[[nodiscard]] constexpr std::string_view failureReasonName(FailureReason r) {
  switch (r) {
    case FailureReason::None: return "none";
    case FailureReason::MotorTemperature: return "motor_temperature";
    case FailureReason::BatteryTemperature: return "battery_temperature";
    case FailureReason::EndOfDischarge: return "end_of_discharge";
    case FailureReason::Stall: return "stall";
    case FailureReason::Thrust: return "thrust";
    case FailureReason::NotHome: return "not_home";
    case FailureReason::Wind: return "wind";
    case FailureReason::Integration: return "integration";
    case FailureReason::Geofence:
      return "geofence";
  }
  return "none";
}

}  // namespace pdm
