// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A horizontal wind vector in the local frame (m/s toward east and north: the air mass's ground velocity),
// and its construction from a meteorological forecast (speed, and the direction it blows FROM, clockwise
// from north). Plain value type.
#include <cmath>
#include <numbers>

namespace pdm {

struct WindVector {
  double east_mps = 0.0;
  double north_mps = 0.0;

  [[nodiscard]] bool calm() const { return east_mps == 0.0 && north_mps == 0.0; }
  [[nodiscard]] double speed() const { return std::hypot(east_mps, north_mps); }
  WindVector operator+(const WindVector& o) const { return {east_mps + o.east_mps, north_mps + o.north_mps}; }
  bool operator==(const WindVector&) const = default;

  // A wind from `from_deg` (meteorological) blows toward from_deg + 180.
  [[nodiscard]] static WindVector fromForecast(double speed_mps, double from_deg) {
    const double a = from_deg * std::numbers::pi / 180.0;
    return {-speed_mps * std::sin(a), -speed_mps * std::cos(a)};
  }
};

}  // namespace pdm
