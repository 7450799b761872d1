// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A waypoint of the mission (paper Section 4) and the target the simulator flies a leg to: position in the
// local frame (x east, y north, z up, metres relative to home), the constraints that apply when flying to it
// (airspeed, bank), and its reward.
#include <string>

namespace pdm {

struct Waypoint {
  int id = 0;
  std::string name;
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double airspeed_mps = 30.0;
  double bank_deg = 20.0;
  double reward = 0.0;

  bool operator==(const Waypoint&) const = default;
};

}  // namespace pdm
