// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/fault_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include "pdm/error.h"

namespace pdm {
namespace {

// Samples kept for the estimates after an alarm: more than any persistence needs at the highest rate.
constexpr std::size_t kRecent = 256;

}  // namespace

FaultDetector::FaultDetector(const VehicleParams& vehicle, double current_sigma_a,
                             FaultDetectorOptions options)
    : vehicle_(vehicle), propulsion_(vehicle_), options_(options) {
  if (!options.valid())
    throw ConfigurationError("fault detector: drift, threshold > 0, persistence >= 1",
                             "FaultDetectorOptions");
  if (!(current_sigma_a >= 0.0))
    throw ConfigurationError("fault detector: current sigma must be >= 0", "current_sigma_a");
  // The difference of two independent measurements with the same noise.
  sigma_i_ = std::max(current_sigma_a, options.min_current_sigma_a);
  sigma_d_ = std::sqrt(2.0) * sigma_i_;
}

double FaultDetector::healthyCurrentA(const TelemetrySample& z) const {
  const double v = z.commanded_airspeed_mps;
  const double eta_p = propulsion_.propellerEfficiency(v);
  if (!(eta_p > 0.0) || !(z.voltage_v > 0.0)) return 0.0;
  const double shaft_w = std::max(0.0, z.commanded_thrust_n) * v / eta_p;
  return shaft_w / (vehicle_.eta_m_nominal * vehicle_.eta_t) / z.voltage_v;
}

std::optional<FaultDiagnosis> FaultDetector::update(const TelemetrySample& z) {
  recent_.push_back(z);
  if (recent_.size() > kRecent) recent_.pop_front();
  if (detected_) return watchFurther(z);
  const double d = z.motor1_current_a - z.motor2_current_a;  // > 0 when motor 2 lost power
  const double g[2] = {-d / sigma_d_, d / sigma_d_};
  for (int j = 0; j < 2; ++j) {
    cusum_[j] = std::max(0.0, cusum_[j] + g[j] - options_.drift);
    if (cusum_[j] == 0.0) last_zero_s_[j] = z.t_s;
    above_[j] = cusum_[j] > options_.threshold ? above_[j] + 1 : 0;
  }
  for (int j = 0; j < 2; ++j) {
    // Both can only alarm together if the currents swap sign within the persistence: take the stronger.
    const int other = 1 - j;
    if (above_[j] >= options_.persistence &&
        !(above_[other] >= options_.persistence && cusum_[other] > cusum_[j])) {
      detected_ = true;
      ++diagnoses_;
      failed_motor_ = j + 1;
      return diagnose(j + 1, z.t_s, last_zero_s_[j]);
    }
  }
  return std::nullopt;
}

std::optional<FaultDiagnosis> FaultDetector::watchFurther(const TelemetrySample& z) {
  const double healthy = healthyCurrentA(z);
  if (!(healthy > 0.0) || !(z.current_a > 1e-6)) return std::nullopt;  // no thrust asked: nothing to compare
  if (ratio_n_ < options_.reference_samples) {
    ratio_sum_ += z.current_a / healthy;
    ++ratio_n_;
    further_zero_s_ = z.t_s;
    return std::nullopt;
  }
  const double expected = ratio_sum_ / ratio_n_ * healthy;
  further_cusum_ = std::max(0.0, further_cusum_ + (z.current_a - expected) / sigma_i_ - options_.drift);
  if (further_cusum_ == 0.0) further_zero_s_ = z.t_s;
  further_above_ = further_cusum_ > options_.threshold ? further_above_ + 1 : 0;
  if (further_above_ < options_.persistence) return std::nullopt;
  FaultDiagnosis d = diagnose(failed_motor_, z.t_s, further_zero_s_);
  d.statistic = further_cusum_;
  ++diagnoses_;
  // Start again from the new drive: a new reference, a new sum.
  ratio_sum_ = 0.0;
  ratio_n_ = 0;
  further_cusum_ = 0.0;
  further_above_ = 0;
  return d;
}

FaultDiagnosis FaultDetector::diagnose(int motor, double t_s, double change_point_s) const {
  FaultDiagnosis f;
  f.t_s = t_s;
  f.motor = motor;
  f.onset_estimate_s = change_point_s;
  f.statistic = cusum_[motor - 1];
  // Estimates from the samples after the change point.
  double share_sum = 0.0, eta_sum = 0.0, current_sum = 0.0, voltage_sum = 0.0, failed_sum = 0.0,
         other_sum = 0.0;
  int n_share = 0, n_eta = 0;
  for (const TelemetrySample& z : recent_) {
    if (z.t_s <= f.onset_estimate_s) continue;
    const double failed = motor == 1 ? z.motor1_current_a : z.motor2_current_a;
    const double other = motor == 1 ? z.motor2_current_a : z.motor1_current_a;
    if (failed + other > 1e-6) {
      share_sum += std::clamp((other - failed) / (other + failed), 0.0, 1.0);
      failed_sum += failed;
      other_sum += other;
      ++n_share;
    }
    const double healthy = healthyCurrentA(z);
    if (healthy > 0.0 && z.current_a > 1e-6) {
      eta_sum += vehicle_.eta_m_nominal * healthy / z.current_a;
      current_sum += z.current_a;
      voltage_sum += z.voltage_v;
      ++n_eta;
    }
  }
  const double eta_nominal = vehicle_.eta_m_nominal;
  f.magnitude_estimate = n_share ? share_sum / n_share : 1.0;
  const double eta_drive = n_eta ? std::clamp(eta_sum / n_eta, 1e-3, eta_nominal) : eta_nominal;
  f.efficiency_samples = n_eta;
  f.magnitude_samples = n_share;
  if (n_share) {
    f.mean_failed_motor_current_a = failed_sum / n_share;
    f.mean_other_motor_current_a = other_sum / n_share;
  }
  if (n_eta) {
    f.mean_current_a = current_sum / n_eta;
    f.mean_voltage_v = voltage_sum / n_eta;
  }
  // eta_drive = eta_nominal - m (eta_nominal - e): the surviving efficiency e of the fully developed fault.
  f.efficiency_estimate =
      f.magnitude_estimate > kMagnitudeToSeparateEfficiency
          ? std::clamp(eta_nominal - (eta_nominal - eta_drive) / f.magnitude_estimate, 1e-3, eta_nominal)
          : eta_drive;
  return f;
}

}  // namespace pdm
