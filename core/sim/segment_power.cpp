// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/segment_power.h"

#include <algorithm>
#include <cmath>

#include "model/atmosphere.h"

namespace pdm {

double segmentThrust(const VehicleModel& model, const FlightSegment& segment, double airspeed_mps) {
  const FlightCondition fc{airspeed_mps, segment.gamma_rad, segment.bank_rad, 0.0};
  const AeroForces f = model.aero().forces(fc, segment.density_kgpm3, segment.kinematic_viscosity_m2ps);
  const VehicleParams& p = model.params();
  // A descent steeper than the glide is flown at zero thrust (no windmilling brake in the model).
  return std::max(0.0,
                  f.drag_n + p.mass_kg * (kGravity_mps2 * std::sin(segment.gamma_rad) + segment.accel_mps2));
}

double segmentPower(const VehicleModel& model, const FlightSegment& segment, double airspeed_mps,
                    const DriveConfig& drive) {
  return model.propulsion()
      .demand(segmentThrust(model, segment, airspeed_mps), airspeed_mps, drive)
      .electrical_power_w;
}

}  // namespace pdm
