// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/sample_drawer.h"

#include <algorithm>
#include <cmath>

#include "mission/mission_flight.h"

namespace pdm {
namespace {

// Resampling keeps a Gaussian inside its range; a range that a sigma makes nearly impossible to hit ends,
// after this many tries, at the nearest valid value instead of looping.
constexpr int kMaxResamples = 1000;
// A factor or a SoC of exactly zero has no meaning: the smallest value accepted.
constexpr double kSmallPositive = 1e-3;

}  // namespace

SampleDrawer::SampleDrawer(const ReplanningProblem& nominal, const UncertaintySettings& u) {
  const Scenario& sc = nominal.scenario;
  const VehicleParams& v = nominal.model->params();
  eta_nominal_ = v.eta_m_nominal;
  start_soc_ = nominal.model->battery().soc(nominal.start.battery.q_b);
  nominal_.ambient_c = v.ambient_temp_c;
  if (sc.environment && sc.environment->wind) nominal_.wind = *sc.environment->wind;
  for (const MotorFault& f : sc.faults) {
    nominal_.fault_efficiency.push_back(f.efficiency);
    nominal_.fault_growth_per_min.push_back(u.fault.growth_per_min_mean.value_or(f.growth_per_min));
  }
  auto add = [&](Kind k, double sigma, int fault = -1) {
    if (sigma > 0.0) dims_.push_back({k, fault, sigma});
  };
  add(Kind::Soc, u.initial_state.soc_sigma);
  add(Kind::BatteryTemp, u.initial_state.battery_temp_sigma_c);
  add(Kind::Motor1Temp, u.initial_state.motor_temp_sigma_c);
  add(Kind::Motor2Temp, u.initial_state.motor_temp_sigma_c);
  for (std::size_t i = 0; i < sc.faults.size(); ++i) {
    add(Kind::Efficiency, u.fault.efficiency_sigma, static_cast<int>(i));
    add(Kind::Growth, u.fault.growth_per_min_sigma, static_cast<int>(i));
  }
  add(Kind::Capacity, u.battery.capacity_rel_sigma);
  add(Kind::Resistance, u.battery.resistance_rel_sigma);
  add(Kind::HeatTransfer, u.motor.heat_transfer_rel_sigma);
  add(Kind::WindSpeed, u.wind.speed_sigma_mps);
  add(Kind::WindDirection, u.wind.direction_sigma_deg);
  add(Kind::Ambient, u.ambient.temp_sigma_c);
}

std::uint64_t SampleDrawer::sourceKey(const Dimension& d) const {
  auto key = [](SampleSource s) { return static_cast<std::uint64_t>(s); };
  switch (d.kind) {
    case Kind::Soc: return key(SampleSource::Soc);
    case Kind::BatteryTemp: return key(SampleSource::BatteryTemp);
    case Kind::Motor1Temp: return key(SampleSource::Motor1Temp);
    case Kind::Motor2Temp: return key(SampleSource::Motor2Temp);
    case Kind::Efficiency: return key(SampleSource::FaultEfficiency) + static_cast<std::uint64_t>(d.fault);
    case Kind::Growth: return key(SampleSource::FaultGrowth) + static_cast<std::uint64_t>(d.fault);
    case Kind::Capacity: return key(SampleSource::Capacity);
    case Kind::Resistance: return key(SampleSource::Resistance);
    case Kind::HeatTransfer: return key(SampleSource::HeatTransfer);
    case Kind::WindSpeed: return key(SampleSource::WindSpeed);
    case Kind::WindDirection: return key(SampleSource::WindDirection);
    case Kind::Ambient: return key(SampleSource::Ambient);
  }
  return 0;
}

std::string SampleDrawer::dimensionName(std::size_t i) const {
  const Dimension& d = dims_.at(i);
  const std::string f = std::to_string(d.fault + 1);
  switch (d.kind) {
    case Kind::Soc: return "soc";
    case Kind::BatteryTemp: return "battery_temp";
    case Kind::Motor1Temp: return "motor1_temp";
    case Kind::Motor2Temp: return "motor2_temp";
    case Kind::Efficiency: return "fault" + f + "_efficiency";
    case Kind::Growth: return "fault" + f + "_growth";
    case Kind::Capacity: return "capacity";
    case Kind::Resistance: return "resistance";
    case Kind::HeatTransfer: return "heat_transfer";
    case Kind::WindSpeed: return "wind_speed";
    case Kind::WindDirection: return "wind_direction";
    case Kind::Ambient: return "ambient";
  }
  return "";
}

double SampleDrawer::expected(const Dimension& d) const {
  switch (d.kind) {
    case Kind::Efficiency: return nominal_.fault_efficiency[static_cast<std::size_t>(d.fault)];
    case Kind::Growth: return nominal_.fault_growth_per_min[static_cast<std::size_t>(d.fault)];
    case Kind::Capacity:
    case Kind::Resistance:
    case Kind::HeatTransfer: return 1.0;
    case Kind::WindSpeed: return nominal_.wind.speed_mps;
    case Kind::WindDirection: return nominal_.wind.from_deg;
    case Kind::Ambient: return nominal_.ambient_c;
    default: return 0.0;  // offsets
  }
}

bool SampleDrawer::valid(const Dimension& d, double x) const {
  switch (d.kind) {
    case Kind::Soc: return start_soc_ + x > 0.0 && start_soc_ + x <= 1.0;
    case Kind::Efficiency: return x > 0.0 && x <= eta_nominal_;
    case Kind::Growth:
    case Kind::WindSpeed: return x >= 0.0;
    case Kind::Capacity:
    case Kind::Resistance:
    case Kind::HeatTransfer: return x > 0.0;
    default: return true;
  }
}

double SampleDrawer::clampToRange(const Dimension& d, double x) const {
  switch (d.kind) {
    case Kind::Soc: return std::clamp(x, kSmallPositive - start_soc_, 1.0 - start_soc_);
    case Kind::Efficiency: return std::clamp(x, kSmallPositive, eta_nominal_);
    case Kind::Growth:
    case Kind::WindSpeed: return std::max(0.0, x);
    case Kind::Capacity:
    case Kind::Resistance:
    case Kind::HeatTransfer: return std::max(kSmallPositive, x);
    default: return x;
  }
}

void SampleDrawer::set(const Dimension& d, double x, SampleDraw& out) const {
  switch (d.kind) {
    case Kind::Soc: out.soc_offset = x; break;
    case Kind::BatteryTemp: out.battery_temp_offset_k = x; break;
    case Kind::Motor1Temp: out.motor1_temp_offset_k = x; break;
    case Kind::Motor2Temp: out.motor2_temp_offset_k = x; break;
    case Kind::Efficiency: out.fault_efficiency[static_cast<std::size_t>(d.fault)] = x; break;
    case Kind::Growth: out.fault_growth_per_min[static_cast<std::size_t>(d.fault)] = x; break;
    case Kind::Capacity: out.capacity_scale = x; break;
    case Kind::Resistance: out.resistance_scale = x; break;
    case Kind::HeatTransfer: out.heat_transfer_scale = x; break;
    case Kind::WindSpeed: out.wind.speed_mps = x; break;
    case Kind::WindDirection: out.wind.from_deg = std::fmod(std::fmod(x, 360.0) + 360.0, 360.0); break;
    case Kind::Ambient: out.ambient_c = x; break;
  }
}

SampleDraw SampleDrawer::draw(std::uint64_t seed, SampleStream stream, std::uint64_t index) const {
  SampleDraw out = nominal_;
  for (const Dimension& d : dims_) {
    SeededRandom rng = sampleRandom(seed, stream, index, sourceKey(d));
    double x = expected(d) + d.sigma * rng.normal();
    for (int tries = 1; !valid(d, x) && tries < kMaxResamples; ++tries) x = expected(d) + d.sigma * rng.normal();
    set(d, valid(d, x) ? x : clampToRange(d, x), out);
  }
  return out;
}

SampleDraw SampleDrawer::at(const std::vector<double>& z) const {
  SampleDraw out = nominal_;
  for (std::size_t i = 0; i < dims_.size() && i < z.size(); ++i) {
    const Dimension& d = dims_[i];
    const double x = expected(d) + d.sigma * z[i];
    set(d, valid(d, x) ? x : clampToRange(d, x), out);
  }
  return out;
}

}  // namespace pdm
