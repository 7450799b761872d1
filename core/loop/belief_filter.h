// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// DX's belief (docs/mission_loop.md#dx-detection-isolation-belief): a bootstrap particle filter over the
// battery circuit's charges (hence SoC), the pack and motor temperatures and, once a fault is diagnosed, the
// surviving efficiency. Particles start as prior draws of the scenario's `uncertainty` block (the filter
// stream of the flight's seed); each telemetry sample propagates them (ParticlePropagator), adds process
// noise and multiplies each weight by the Gaussian likelihood of the measured voltage, pack current and
// temperatures, with the sensor sigmas given explicitly (never inferred). Systematic resampling when the
// effective sample size falls below a share of N. Its particles seed the decision maker's planning samples.
// Deterministic given the seed; one instance per flight; not thread-safe.
#include <cstdint>
#include <optional>
#include <vector>

#include "loop/belief_particle.h"
#include "loop/fault_detector.h"
#include "loop/particle_propagator.h"
#include "loop/telemetry_sample.h"
#include "mission/loop_settings.h"
#include "mission/replanning_problem.h"
#include "mission/seeded_random.h"
#include "mission/uncertainty_settings.h"

namespace pdm {

struct BeliefFilterOptions {
  int particles = 200;
  double resample_below = 0.5;  // resample when ESS < resample_below * N
  // Floors of the likelihood's sigmas: the propagator integrates the battery under the power interpolated
  // between two telemetry samples, not the simulator's exact segment profile, so even a perfect sensor
  // (sigma 0) has this much model error. sigma used = sqrt(sensor^2 + floor^2).
  double voltage_floor_v = 0.01;
  double current_floor_a = 0.05;
  double temp_floor_c = 0.1;
  // Process noise floors (per sqrt(s)) so that particles stay diverse after resampling even when the
  // scenario declares none; the scenario's process_noise is used when larger.
  double soc_noise_per_sqrt_s = 2e-4;
  double temp_noise_c_per_sqrt_s = 0.02;
  double efficiency_noise_per_sqrt_s = 0.002;
  // The spread of the efficiency around DX's estimate at diagnosis, when the prior's efficiency_sigma is 0.
  double efficiency_sigma_at_diagnosis = 0.05;
  [[nodiscard]] bool valid() const {
    return particles >= 1 && resample_below >= 0.0 && resample_below <= 1.0;
  }
};

struct BeliefSummary {
  double t_s = 0.0;
  double soc_mean = 0.0, soc_sd = 0.0;
  double battery_temp_c = 0.0;
  double motor1_temp_c = 0.0, motor2_temp_c = 0.0;
  double motor1_temp_sd_c = 0.0, motor2_temp_sd_c = 0.0;
  double efficiency_mean = 0.0, efficiency_sd = 0.0;  // 0 before a diagnosis
  double ess = 0.0;                                   // effective sample size
  bool operator==(const BeliefSummary&) const = default;
};

class BeliefFilter {
 public:
  // `takeoff`: the decision maker's nominal problem at take-off (no fault known). Throws
  // std::invalid_argument for invalid options.
  BeliefFilter(const ReplanningProblem& takeoff, const UncertaintySettings& prior,
               const SensorSettings& sensors, std::uint64_t seed, BeliefFilterOptions options = {});

  // Propagates to z.t_s (from the previous sample) and weights by z.
  void update(const TelemetrySample& z);
  // From now on every particle carries the diagnosed fault: motor, magnitude and an efficiency drawn around
  // the estimate with `efficiency_sigma` (0 = exact). By default the spread is the prior's (or the option's
  // when that is 0) combined with the estimate's own standard error (estimateStandardError).
  void diagnose(const FaultDiagnosis& d, double growth_per_min, std::optional<double> efficiency_sigma = {});

  [[nodiscard]] const std::vector<BeliefParticle>& particles() const { return particles_; }
  [[nodiscard]] const std::vector<double>& weights() const { return weights_; }  // normalised
  [[nodiscard]] int failedMotor() const { return failed_motor_; }
  [[nodiscard]] BeliefSummary summary() const;
  // `k` particles drawn by systematic resampling of the weights (the DM's planning seeds); `salt`
  // distinguishes several draws at the same sample.
  [[nodiscard]] std::vector<BeliefParticle> draw(int k, std::uint64_t salt) const;

  // The log-likelihood of measurement z given a particle's prediction (the weight update, exposed for tests).
  [[nodiscard]] double logLikelihood(const PredictedMeasurement& m, const TelemetrySample& z) const;
  // The standard error of DX's efficiency estimate from the sensors' noise as this filter models it (each
  // sigma with its floor) over the samples the estimate averaged; 0 when it averaged none.
  [[nodiscard]] double estimateStandardError(const FaultDiagnosis& d) const;

 private:
  void addProcessNoise(BeliefParticle& p, double dt_s, SeededRandom& rng) const;
  void resampleIfDegenerate();

  std::vector<BeliefParticle> particles_;
  std::vector<double> weights_;
  SensorSettings sensors_;
  UncertaintySettings prior_;
  BeliefFilterOptions options_;
  ParticlePropagator propagator_;
  std::uint64_t seed_;
  double eta_nominal_ = 0.85;
  bool has_last_ = false;
  TelemetrySample last_;
  long updates_ = 0;
  int failed_motor_ = 0;
};

}  // namespace pdm
