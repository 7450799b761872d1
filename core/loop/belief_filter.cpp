// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/belief_filter.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "pdm/error.h"
#include "uncertainty/sample_drawer.h"
#include "uncertainty/sample_problem.h"
#include "uncertainty/sample_streams.h"

namespace pdm {
namespace {

// Source keys of the filter stream's generators (index = particle, cell = update count).
enum FilterSource : std::uint64_t { kNoise = 1, kResample = 2, kDiagnosis = 3, kDraw = 4 };

double gaussLog(double residual, double sigma) {
  return -0.5 * (residual * residual) / (sigma * sigma);
}

double sigmaWithFloor(double sensor, double floor) {
  return std::sqrt(sensor * sensor + floor * floor);
}

// Systematic resampling: N equally spaced pointers into the cumulative weights, offset by one uniform u.
std::vector<std::size_t> systematic(const std::vector<double>& w, std::size_t n, double u) {
  std::vector<std::size_t> idx;
  idx.reserve(n);
  double cumulative = w.empty() ? 0.0 : w[0];
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double target = (static_cast<double>(i) + u) / static_cast<double>(n);
    while (target > cumulative && j + 1 < w.size()) cumulative += w[++j];
    idx.push_back(j);
  }
  return idx;
}

}  // namespace

BeliefFilter::BeliefFilter(const ReplanningProblem& takeoff, const UncertaintySettings& prior,
                           const SensorSettings& sensors, std::uint64_t seed, BeliefFilterOptions options)
    : sensors_(sensors), prior_(prior), options_(options), seed_(seed) {
  if (!options.valid())
    throw ConfigurationError("belief filter: particles >= 1, resample_below in [0, 1]",
                             "BeliefFilterOptions");
  eta_nominal_ = takeoff.model->params().eta_m_nominal;
  const SampleDrawer drawer(takeoff, prior);
  const auto n = static_cast<std::size_t>(options.particles);
  particles_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const SampleDraw d = drawer.draw(seed, SampleStream::Filter, i);
    const auto problem = makeSampleProblem(takeoff, d, nullptr);
    BeliefParticle p;
    p.battery = problem->start.battery;
    p.motor1_temp_k = problem->start.motor1_temp_k;
    p.motor2_temp_k = problem->start.motor2_temp_k;
    p.params = {d.capacity_scale, d.resistance_scale, d.heat_transfer_scale, d.ambient_c};
    p.model = problem->model;
    p.origin = i;
    particles_.push_back(std::move(p));
  }
  weights_.assign(n, 1.0 / static_cast<double>(n));
}

double BeliefFilter::logLikelihood(const PredictedMeasurement& m, const TelemetrySample& z) const {
  const double sv = sigmaWithFloor(sensors_.voltage_sigma_v, options_.voltage_floor_v);
  const double si = sigmaWithFloor(sensors_.current_sigma_a, options_.current_floor_a);
  const double st = sigmaWithFloor(sensors_.temp_sigma_c, options_.temp_floor_c);
  return gaussLog(z.voltage_v - m.voltage_v, sv) + gaussLog(z.current_a - m.current_a, si) +
         gaussLog(z.battery_temp_c - m.battery_temp_c, st) + gaussLog(z.motor1_temp_c - m.motor1_temp_c, st) +
         gaussLog(z.motor2_temp_c - m.motor2_temp_c, st);
}

void BeliefFilter::addProcessNoise(BeliefParticle& p, double dt_s, SeededRandom& rng) const {
  const double root = std::sqrt(dt_s);
  const double soc_sigma =
      std::max(prior_.process_noise.soc_per_sqrt_s, options_.soc_noise_per_sqrt_s) * root;
  const double temp_sigma =
      std::max(prior_.process_noise.temp_c_per_sqrt_s, options_.temp_noise_c_per_sqrt_s) * root;
  const BatteryParams& b = p.model->battery().params();
  p.battery.q_b = std::min(b.qMax, p.battery.q_b + soc_sigma * b.CMax * rng.normal());
  p.battery.temp_k += temp_sigma * rng.normal();
  p.motor1_temp_k += temp_sigma * rng.normal();
  p.motor2_temp_k += temp_sigma * rng.normal();
  if (failed_motor_ != 0)
    p.efficiency = std::clamp(p.efficiency + options_.efficiency_noise_per_sqrt_s * root * rng.normal(), 1e-3,
                              eta_nominal_);
}

void BeliefFilter::update(const TelemetrySample& z) {
  const bool propagate = has_last_ && z.t_s > last_.t_s;
  std::vector<double> log_w(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    BeliefParticle& p = particles_[i];
    if (propagate) {
      propagator_.propagate(p, last_, z, failed_motor_);
      SeededRandom rng =
          cellRandom(seed_, SampleStream::Filter, i, kNoise, static_cast<std::uint64_t>(updates_));
      addProcessNoise(p, z.t_s - last_.t_s, rng);
    }
    log_w[i] = std::log(std::max(weights_[i], 1e-300)) +
               logLikelihood(ParticlePropagator::predict(p, z, failed_motor_), z);
  }
  // Normalise in the log domain so that a very unlikely measurement does not underflow every weight.
  const double top = *std::max_element(log_w.begin(), log_w.end());
  double sum = 0.0;
  for (std::size_t i = 0; i < log_w.size(); ++i) sum += (weights_[i] = std::exp(log_w[i] - top));
  for (double& w : weights_) w /= sum;
  last_ = z;
  has_last_ = true;
  resampleIfDegenerate();
  ++updates_;
}

void BeliefFilter::resampleIfDegenerate() {
  const double sq = std::inner_product(weights_.begin(), weights_.end(), weights_.begin(), 0.0);
  const double n = static_cast<double>(particles_.size());
  if (1.0 / sq >= options_.resample_below * n) return;
  SeededRandom rng =
      cellRandom(seed_, SampleStream::Filter, 0, kResample, static_cast<std::uint64_t>(updates_));
  const auto idx = systematic(weights_, particles_.size(), rng.uniform01());
  std::vector<BeliefParticle> next;
  next.reserve(idx.size());
  for (std::size_t j : idx) next.push_back(particles_[j]);
  particles_ = std::move(next);
  weights_.assign(particles_.size(), 1.0 / n);
}

void BeliefFilter::diagnose(const FaultDiagnosis& d, double growth_per_min,
                            std::optional<double> efficiency_sigma) {
  failed_motor_ = d.motor;
  double sigma = 0.0;
  if (efficiency_sigma) {
    sigma = std::max(0.0, *efficiency_sigma);
  } else {
    // The prior's spread around the estimate, updated by what the samples since the change point measured
    // (a product of Gaussians): DX's estimate is far tighter than the prior once it has averaged a few
    // samples, and planning on the prior's spread would make every route after the fault needlessly timid.
    const double prior = prior_.fault.efficiency_sigma > 0.0 ? prior_.fault.efficiency_sigma
                                                             : options_.efficiency_sigma_at_diagnosis;
    const double se = estimateStandardError(d);
    sigma = se > 0.0 ? 1.0 / std::sqrt(1.0 / (prior * prior) + 1.0 / (se * se)) : prior;
  }
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    SeededRandom rng = cellRandom(seed_, SampleStream::Filter, i, kDiagnosis, 0);
    BeliefParticle& p = particles_[i];
    p.magnitude = std::clamp(d.magnitude_estimate, 0.0, 1.0);
    double e = d.efficiency_estimate + sigma * rng.normal();
    for (int tries = 0; (e <= 0.0 || e > eta_nominal_) && tries < 1000; ++tries)
      e = d.efficiency_estimate + sigma * rng.normal();
    p.efficiency = std::clamp(e, 1e-3, eta_nominal_);
    p.growth_per_s = std::max(0.0, growth_per_min) / 60.0;
  }
}

double BeliefFilter::estimateStandardError(const FaultDiagnosis& d) const {
  if (d.efficiency_samples < 1 || !(d.mean_current_a > 0.0) || !(d.mean_voltage_v > 0.0)) return 0.0;
  const double si = sigmaWithFloor(sensors_.current_sigma_a, options_.current_floor_a);
  const double sv = sigmaWithFloor(sensors_.voltage_sigma_v, options_.voltage_floor_v);
  // The drive efficiency D = eta_n H / I of each sample carries the pack current's relative error and,
  // through the healthy current H ~ P / V, the voltage's.
  const double m = d.magnitude_estimate;
  const double drive = eta_nominal_ - m * (eta_nominal_ - d.efficiency_estimate);
  const double relative = std::hypot(si / d.mean_current_a, sv / d.mean_voltage_v);
  const double se_drive = drive * relative / std::sqrt(static_cast<double>(d.efficiency_samples));
  if (m <= kMagnitudeToSeparateEfficiency) return se_drive;  // the estimate is the drive's efficiency
  // e = eta_n - (eta_n - D) / m: the magnitude's error enters too. The share m = (o - f) / (o + f) of each
  // sample moves by 2 sigma sqrt(o^2 + f^2) / (o + f)^2 with the motor currents' noise.
  double se_m = 0.0;
  const double o = d.mean_other_motor_current_a, f = d.mean_failed_motor_current_a;
  if (d.magnitude_samples > 0 && o + f > 0.0)
    se_m = 2.0 * si * std::hypot(o, f) / ((o + f) * (o + f)) /
           std::sqrt(static_cast<double>(d.magnitude_samples));
  return std::hypot(se_drive / m, (eta_nominal_ - drive) / (m * m) * se_m);
}

BeliefSummary BeliefFilter::summary() const {
  BeliefSummary s;
  s.t_s = last_.t_s;
  double soc2 = 0.0, eff2 = 0.0, sq = 0.0, m1sq = 0.0, m2sq = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const BeliefParticle& p = particles_[i];
    const double w = weights_[i];
    const double soc = p.soc();
    s.soc_mean += w * soc;
    soc2 += w * soc * soc;
    s.battery_temp_c += w * (p.battery.temp_k - kCelsiusToKelvin);
    const double m1 = p.motor1_temp_k - kCelsiusToKelvin, m2 = p.motor2_temp_k - kCelsiusToKelvin;
    s.motor1_temp_c += w * m1;
    s.motor2_temp_c += w * m2;
    m1sq += w * m1 * m1;
    m2sq += w * m2 * m2;
    s.efficiency_mean += w * p.efficiency;
    eff2 += w * p.efficiency * p.efficiency;
    sq += w * w;
  }
  s.soc_sd = std::sqrt(std::max(0.0, soc2 - s.soc_mean * s.soc_mean));
  s.motor1_temp_sd_c = std::sqrt(std::max(0.0, m1sq - s.motor1_temp_c * s.motor1_temp_c));
  s.motor2_temp_sd_c = std::sqrt(std::max(0.0, m2sq - s.motor2_temp_c * s.motor2_temp_c));
  s.efficiency_sd = std::sqrt(std::max(0.0, eff2 - s.efficiency_mean * s.efficiency_mean));
  s.ess = sq > 0.0 ? 1.0 / sq : 0.0;
  return s;
}

std::vector<BeliefParticle> BeliefFilter::draw(int k, std::uint64_t salt) const {
  SeededRandom rng =
      cellRandom(seed_, SampleStream::Filter, salt, kDraw, static_cast<std::uint64_t>(updates_));
  std::vector<BeliefParticle> out;
  for (std::size_t j : systematic(weights_, static_cast<std::size_t>(std::max(k, 0)), rng.uniform01()))
    out.push_back(particles_[j]);
  return out;
}

}  // namespace pdm
