// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A motor fault descriptor (docs/formats.md#scenario-files-pdm-scenario-version-1): motor `motor` stops producing power (its rotor still
// turns) and the surviving motor works at efficiency eta = eta_nominal - magnitude (eta_nominal - efficiency).
// The onset is either a fraction of a leg of the initial route or an absolute mission time.

namespace pdm {

struct FaultOnset {
  enum class Kind { Leg, Time };
  Kind kind = Kind::Leg;
  int leg_from = 2;        // Kind::Leg: the leg leg_from -> leg_to of the initial route
  int leg_to = 3;
  double fraction = 0.5;   // of the leg's flight time, in [0, 1]
  double time_s = 0.0;     // Kind::Time: seconds from mission start

  bool operator==(const FaultOnset&) const = default;
};

struct MotorFault {
  int motor = 2;              // the motor that fails (1 or 2)
  double efficiency = 0.4;    // surviving motor's efficiency when fully developed
  double magnitude = 1.0;     // in [0, 1]
  FaultOnset onset;
  double growth_per_min = 0.0;  // after onset the magnitude grows by this much per minute, capped at 1

  [[nodiscard]] double survivingEfficiency(double eta_nominal) const {
    return eta_nominal - magnitude * (eta_nominal - efficiency);
  }
  bool operator==(const MotorFault&) const = default;
};

}  // namespace pdm
