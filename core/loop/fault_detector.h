// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// DX's detection and isolation (docs/mission_loop.md#dx-detection-isolation-belief): the nominal (healthy)
// vehicle splits the pack current equally between its motors, so the residual of each motor's measured
// current against that prediction is zero-mean noise while healthy, and a motor that loses power shows a
// negative residual with its twin's positive. For each motor j a one-sided CUSUM (Page) on
// g_j = (I_other - I_j) / (sqrt 2 sigma_I) - k accumulates evidence that j failed; it alarms when the sum
// stays above h for `persistence` consecutive samples, which isolates j. The magnitude and the surviving
// efficiency are then estimated from the samples since the change point: the share of the current j lost, and
// the drive efficiency implied by the measured pack current against the healthy current the commanded thrust
// needs. The current noise is always given explicitly. Several faults (docs/simulator.md, "Several faults"):
// after the first alarm a second stage watches the pack current against the diagnosed drive (its ratio to the
// healthy current, learnt over a reference window) with a one-sided CUSUM of the same drift, threshold and
// persistence; a further loss of efficiency of the failed motor (a second fault of it, or growth) raises a
// further diagnosis of the same motor, re-estimated from the samples after the new change point, and the
// stage starts again. A fault of the other motor leaves no motor driving: the flight fails at its onset, so
// there is nothing to detect. Not thread-safe.
#include <deque>
#include <optional>

#include "loop/telemetry_sample.h"
#include "model/propulsion.h"
#include "model/vehicle_params.h"

namespace pdm {

struct FaultDetectorOptions {
  // k, the CUSUM's reference value, in standard deviations of the residual: shifts well above 2k are
  // detected within a few samples, smaller ones slowly.
  double drift = 2.0;
  // h, in standard deviations. With k = 2 and h = 10 the in-control average run length (Siegmund's
  // approximation) is about 1e18 samples: no false alarm from Gaussian noise in any campaign.
  double threshold = 10.0;
  int persistence = 3;                // consecutive samples above h before the alarm
  double min_current_sigma_a = 0.01;  // the residual's scale when the sensor is perfect (sigma 0)
  // After a diagnosis: samples that set the second stage's reference ratio of pack current to healthy
  // current. Its mean of n noisy ratios carries an error of about sigma_I / sqrt(n) in current: 20 keeps
  // that below a quarter of the drift.
  int reference_samples = 20;
  [[nodiscard]] bool valid() const {
    return drift > 0.0 && threshold > 0.0 && persistence >= 1 && min_current_sigma_a > 0.0 &&
           reference_samples >= 1;
  }
};

// Below this estimated magnitude the fault is too small to tell its surviving efficiency from the drive's:
// the diagnosis takes the drive's efficiency as it is (FaultDetector, BeliefFilter::estimateStandardError).
inline constexpr double kMagnitudeToSeparateEfficiency = 0.05;

struct FaultDiagnosis {
  double t_s = 0.0;                  // when the alarm was raised
  int motor = 0;                     // isolated: the motor that lost power (1 or 2)
  double onset_estimate_s = 0.0;     // the change point: the last sample at which the CUSUM was zero
  double magnitude_estimate = 1.0;   // in [0, 1]
  double efficiency_estimate = 0.0;  // the surviving efficiency when fully developed (the descriptor's)
  double statistic = 0.0;            // the CUSUM at the alarm, in standard deviations
  // What the estimates averaged, so that their standard errors can be told from the sensors' noise
  // (BeliefFilter::estimateStandardError): the samples since the change point behind each estimate, and
  // their mean pack current, voltage and motor currents.
  int efficiency_samples = 0;
  int magnitude_samples = 0;
  double mean_current_a = 0.0;
  double mean_voltage_v = 0.0;
  double mean_failed_motor_current_a = 0.0;
  double mean_other_motor_current_a = 0.0;
};

class FaultDetector {
 public:
  // Throws std::invalid_argument for invalid options or a negative sigma.
  FaultDetector(const VehicleParams& vehicle, double current_sigma_a, FaultDetectorOptions options = {});

  // Feeds one telemetry sample (in time order); returns the diagnosis on the sample that raises an alarm
  // (the first, or a further one of the same motor).
  std::optional<FaultDiagnosis> update(const TelemetrySample& z);
  [[nodiscard]] bool detected() const { return detected_; }
  [[nodiscard]] int diagnoses() const { return diagnoses_; }
  // The second stage's CUSUM (a further efficiency loss), in standard deviations of the pack current.
  [[nodiscard]] double furtherStatistic() const { return further_cusum_; }
  // The CUSUM of "motor j failed" (j = 1, 2), in standard deviations.
  [[nodiscard]] double statistic(int motor) const { return cusum_[motor == 1 ? 0 : 1]; }
  // The healthy pack current the commanded thrust needs at the measured voltage (the nominal prediction).
  [[nodiscard]] double healthyCurrentA(const TelemetrySample& z) const;

 private:
  [[nodiscard]] FaultDiagnosis diagnose(int motor, double t_s, double change_point_s) const;
  std::optional<FaultDiagnosis> watchFurther(const TelemetrySample& z);

  VehicleParams vehicle_;
  Propulsion propulsion_;
  double sigma_d_;
  FaultDetectorOptions options_;
  double cusum_[2] = {0.0, 0.0};
  int above_[2] = {0, 0};
  double last_zero_s_[2] = {0.0, 0.0};
  std::deque<TelemetrySample> recent_;
  bool detected_ = false;
  int diagnoses_ = 0;
  int failed_motor_ = 0;
  double sigma_i_ = 0.0;  // of one pack-current measurement
  // The second stage: the reference ratio (mean of ratio_sum_ over ratio_n_ samples), then its CUSUM.
  double ratio_sum_ = 0.0;
  int ratio_n_ = 0;
  double further_cusum_ = 0.0;
  int further_above_ = 0;
  double further_zero_s_ = 0.0;
};

}  // namespace pdm
