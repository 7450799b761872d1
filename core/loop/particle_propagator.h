// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The belief filter's process and measurement models (docs/mission_loop.md#dx-detection-isolation-belief): between two telemetry
// samples a particle's battery circuit and temperatures are integrated (classical Runge-Kutta, steps of at
// most `max_step_s`, well inside the stability of the 1 s polarisation time constant) under the electrical
// power the commanded thrust needs through the particle's drive, taken linear in time between the two
// samples' guidance; the pack current is that power over the particle's terminal voltage, split by the
// drive's shares. The same equations as the simulator's right-hand side (sim/flight_dynamics.cpp), so a
// particle with the truth's parameters follows the truth. Stateless apart from its options; thread-safe.
#include "loop/belief_particle.h"
#include "loop/telemetry_sample.h"

namespace pdm {

// What a particle predicts the sensors read.
struct PredictedMeasurement {
  double voltage_v = 0.0;
  double current_a = 0.0;
  double motor1_current_a = 0.0;
  double motor2_current_a = 0.0;
  double battery_temp_c = 0.0;
  double motor1_temp_c = 0.0;
  double motor2_temp_c = 0.0;
};

class ParticlePropagator {
 public:
  explicit ParticlePropagator(double max_step_s = 0.5) : max_step_s_(max_step_s) {}

  // The electrical power the sample's commanded thrust needs through `drive` of `model`'s vehicle.
  [[nodiscard]] static double electricalPowerW(const VehicleModel& model, const TelemetrySample& z,
                                               const DriveConfig& drive);
  // Integrates `p` from `from.t_s` to `to.t_s` with motor `failed_motor` diagnosed (0: none).
  void propagate(BeliefParticle& p, const TelemetrySample& from, const TelemetrySample& to,
                 int failed_motor) const;
  [[nodiscard]] static PredictedMeasurement predict(const BeliefParticle& p, const TelemetrySample& z,
                                                    int failed_motor);

 private:
  double max_step_s_;
};

}  // namespace pdm
