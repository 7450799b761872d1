// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The forecast operating conditions of a mission (docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys, `environment`): the mean wind and
// the ambient temperature. Absent values keep today's behaviour (calm air, the vehicle's ambient). Plain data.
#include <optional>

namespace pdm {

struct WindForecast {
  double speed_mps = 0.0;
  double from_deg = 0.0;  // meteorological: the direction the wind blows from, clockwise from north
  bool operator==(const WindForecast&) const = default;
};

struct Environment {
  std::optional<WindForecast> wind;
  // Replaces the battery's ambient Ta and the motors' ambient; the motor heat-transfer coefficient, calibrated
  // at the vehicle's standard ambient (eq 22), is not recomputed from it.
  std::optional<double> ambient_temp_c;
  bool operator==(const Environment&) const = default;
};

}  // namespace pdm
