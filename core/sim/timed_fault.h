// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Motor faults at absolute mission times, and the drive they leave (docs/simulator.md, "Several faults").
// Each fault acts from its own onset. Faults of one motor leave the survivor at the lowest efficiency among
// those begun, and that motor's loss at the largest magnitude among them; once both motors have a fault
// whose magnitude is above zero, no motor drives (power capacity 0: any thrust needed is a `thrust`
// failure). So adding a fault never raises the efficiency, the power capacity or the survivor's current
// share at any time: it never lowers the energy a route needs nor raises the best reward. Plain data and
// pure functions.
#include <vector>

#include "model/propulsion.h"
#include "model/vehicle_params.h"

namespace pdm {

// A fault that switches the drive at an absolute mission time. With growth its magnitude rises after onset
// by growth_per_s, held constant within each 1 s cell from the onset (so the integrator restarts on that
// grid only while it grows), capped at 1.
struct TimedFault {
  double onset_s = 0.0;
  int motor = 2;            // the motor that fails (1 or 2)
  double efficiency = 0.4;  // the survivor's efficiency when fully developed (the fault descriptor's)
  double magnitude = 1.0;   // at onset, in [0, 1]
  double growth_per_s = 0.0;
  int descriptor = -1;  // index of the scenario fault it comes from (-1: none)

  [[nodiscard]] bool grows() const { return growth_per_s > 0.0 && magnitude < 1.0; }
  // The magnitude in force at time t >= onset.
  [[nodiscard]] double magnitudeAt(double t_s) const;
  // The survivor's efficiency this fault alone leaves at time t >= onset: eta_nominal - m (eta_nominal - e).
  [[nodiscard]] double survivorEfficiencyAt(double t_s, double eta_nominal) const {
    return eta_nominal - magnitudeAt(t_s) * (eta_nominal - efficiency);
  }
};

// The drive in force at t_s under every fault whose onset is at or before t_s (healthy without one).
[[nodiscard]] DriveConfig driveAt(const std::vector<TimedFault>& faults, const VehicleParams& vehicle,
                                  double t_s);
// The next time after t_s at which a begun, still growing fault's magnitude steps (+inf when none).
[[nodiscard]] double nextGrowthStep(const std::vector<TimedFault>& faults, double t_s);
// The begun fault with the latest onset at t_s (nullptr before the first): what the loop reports as "the"
// fault of a truth sample.
[[nodiscard]] const TimedFault* latestFaultAt(const std::vector<TimedFault>& faults, double t_s);

}  // namespace pdm
