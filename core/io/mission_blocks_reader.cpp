// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/mission_blocks_reader.h"

#include "io/scenario_rules.h"

namespace pdm {
namespace {

namespace rules = scenario_rules;
constexpr Presence kOpt = Presence::Optional;

// A sigma: optional, rules::kSigma.
void sigma(JsonObjectReader& r, std::string_view key, double& out) {
  if (auto v = r.number(key, kOpt, rules::kSigma)) out = *v;
}

}  // namespace

void readEnvironment(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("environment", kOpt);
  if (!r) return;
  Environment env;
  if (auto w = r->object("wind", kOpt)) {
    WindForecast wind;
    if (auto v = w->number("speed_mps", kOpt, rules::kWindSpeed_mps)) wind.speed_mps = *v;
    if (auto v = w->number("from_deg", kOpt, rules::kWindFrom_deg)) wind.from_deg = *v;
    w->finish();
    env.wind = wind;
  }
  if (auto v = r->number("ambient_temp_c", kOpt, rules::kAmbientTemp_c)) env.ambient_temp_c = *v;
  r->finish();
  s.environment = env;
}

void readUncertainty(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("uncertainty", kOpt);
  if (!r) {
    if (s.simulation.mode == SimulationMode::Stochastic)
      root.issues().add(root.pathOf("uncertainty"), rules::kUncertaintyRequired);
    return;
  }
  UncertaintySettings u;
  if (auto v = r->integer("samples", kOpt, rules::kSamples)) u.samples = static_cast<int>(*v);
  if (auto v = r->number("risk", kOpt, rules::kRisk)) u.risk = *v;
  if (auto b = r->object("initial_state", kOpt)) {
    sigma(*b, "soc_sigma", u.initial_state.soc_sigma);
    sigma(*b, "battery_temp_sigma_c", u.initial_state.battery_temp_sigma_c);
    sigma(*b, "motor_temp_sigma_c", u.initial_state.motor_temp_sigma_c);
    b->finish();
  }
  if (auto b = r->object("fault", kOpt)) {
    sigma(*b, "efficiency_sigma", u.fault.efficiency_sigma);
    if (auto v = b->number("growth_per_min_mean", kOpt, rules::kGrowthMean_per_min))
      u.fault.growth_per_min_mean = *v;
    sigma(*b, "growth_per_min_sigma", u.fault.growth_per_min_sigma);
    b->finish();
  }
  if (auto b = r->object("battery", kOpt)) {
    sigma(*b, "capacity_rel_sigma", u.battery.capacity_rel_sigma);
    sigma(*b, "resistance_rel_sigma", u.battery.resistance_rel_sigma);
    b->finish();
  }
  if (auto b = r->object("motor", kOpt)) {
    sigma(*b, "heat_transfer_rel_sigma", u.motor.heat_transfer_rel_sigma);
    b->finish();
  }
  if (auto b = r->object("wind", kOpt)) {
    sigma(*b, "speed_sigma_mps", u.wind.speed_sigma_mps);
    sigma(*b, "direction_sigma_deg", u.wind.direction_sigma_deg);
    sigma(*b, "gust_sigma_mps", u.wind.gust_sigma_mps);
    if (auto v = b->number("gust_time_constant_s", kOpt, rules::kGustTimeConstant_s))
      u.wind.gust_time_constant_s = *v;
    b->finish();
  }
  if (auto b = r->object("ambient", kOpt)) {
    sigma(*b, "temp_sigma_c", u.ambient.temp_sigma_c);
    b->finish();
  }
  if (auto b = r->object("process_noise", kOpt)) {
    sigma(*b, "soc_per_sqrt_s", u.process_noise.soc_per_sqrt_s);
    sigma(*b, "temp_c_per_sqrt_s", u.process_noise.temp_c_per_sqrt_s);
    b->finish();
  }
  r->finish();
  s.uncertainty = u;
}

void readSensors(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("sensors", kOpt);
  if (!r) return;
  SensorSettings x;
  if (auto v = r->number("rate_hz", kOpt, rules::kSensorRate_hz)) x.rate_hz = *v;
  sigma(*r, "voltage_sigma_v", x.voltage_sigma_v);
  sigma(*r, "current_sigma_a", x.current_sigma_a);
  sigma(*r, "temp_sigma_c", x.temp_sigma_c);
  sigma(*r, "position_sigma_m", x.position_sigma_m);
  sigma(*r, "airspeed_sigma_mps", x.airspeed_sigma_mps);
  r->finish();
  s.sensors = x;
}

void readDm(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("dm", kOpt);
  if (!r) return;
  DmSettings d;
  if (auto v = r->number("latency_s", kOpt, rules::kLatency_s)) d.latency_s = *v;
  if (const auto* band = r->array("deviation_band", kOpt)) {
    const std::string path = r->pathOf("deviation_band");
    if (band->size() != 2) {
      r->issues().add(path, rules::kBandShape);
    } else {
      const auto lo =
          readNumber((*band)[0], jsonPointerChild(path, std::size_t{0}), r->issues(), rules::kBandQuantile);
      const auto hi =
          readNumber((*band)[1], jsonPointerChild(path, std::size_t{1}), r->issues(), rules::kBandQuantile);
      if (lo && hi && !(*lo < *hi)) r->issues().add(path, rules::kBandOrder);
      if (lo && hi) d.deviation_band = {*lo, *hi};
    }
  }
  if (auto v = r->integer("deviation_samples", kOpt, rules::kDeviationSamples))
    d.deviation_samples = static_cast<int>(*v);
  if (auto v = r->number("min_replan_interval_s", kOpt, rules::kMinReplanInterval_s))
    d.min_replan_interval_s = *v;
  r->finish();
  s.dm = d;
}

void readTruth(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("truth", kOpt);
  if (!r) return;
  TruthSettings t;
  constexpr ValueRange kRelative = rules::kTruthRelative;
  if (auto b = r->object("battery", kOpt)) {
    if (auto v = b->number("capacity_rel", kOpt, kRelative)) t.capacity_rel = *v;
    if (auto v = b->number("resistance_rel", kOpt, kRelative)) t.resistance_rel = *v;
    b->finish();
  }
  if (auto b = r->object("motor", kOpt)) {
    if (auto v = b->number("heat_transfer_rel", kOpt, kRelative)) t.heat_transfer_rel = *v;
    b->finish();
  }
  r->finish();
  s.truth = t;
}

}  // namespace pdm
