// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/mission_blocks_reader.h"

namespace pdm {
namespace {

using R = ValueRange;
constexpr Presence kOpt = Presence::Optional;

// A sigma: optional, >= 0 (docs/formats.md#uncertainty-wind-and-the-mission-loop-scenario-keys: every uncertainty.*_sigma* >= 0).
void sigma(JsonObjectReader& r, std::string_view key, double& out) {
  if (auto v = r.number(key, kOpt, R::nonNegative())) out = *v;
}

}  // namespace

void readEnvironment(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("environment", kOpt);
  if (!r) return;
  Environment env;
  if (auto w = r->object("wind", kOpt)) {
    WindForecast wind;
    if (auto v = w->number("speed_mps", kOpt, R::nonNegative())) wind.speed_mps = *v;
    if (auto v = w->number("from_deg", kOpt, ValueRange{0.0, 360.0, false, true})) wind.from_deg = *v;
    w->finish();
    env.wind = wind;
  }
  if (auto v = r->number("ambient_temp_c", kOpt, R::closed(-60.0, 60.0))) env.ambient_temp_c = *v;
  r->finish();
  s.environment = env;
}

void readUncertainty(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("uncertainty", kOpt);
  if (!r) {
    if (s.simulation.mode == "stochastic")
      root.issues().add(root.pathOf("uncertainty"),
                        "is required when simulation.mode is \"stochastic\" (it says what is uncertain)");
    return;
  }
  UncertaintySettings u;
  if (auto v = r->integer("samples", kOpt, R::closed(1.0, 1e6))) u.samples = static_cast<int>(*v);
  if (auto v = r->number("risk", kOpt, R::open(0.0, 1.0))) u.risk = *v;
  if (auto b = r->object("initial_state", kOpt)) {
    sigma(*b, "soc_sigma", u.initial_state.soc_sigma);
    sigma(*b, "battery_temp_sigma_c", u.initial_state.battery_temp_sigma_c);
    sigma(*b, "motor_temp_sigma_c", u.initial_state.motor_temp_sigma_c);
    b->finish();
  }
  if (auto b = r->object("fault", kOpt)) {
    sigma(*b, "efficiency_sigma", u.fault.efficiency_sigma);
    if (auto v = b->number("growth_per_min_mean", kOpt, R::nonNegative())) u.fault.growth_per_min_mean = *v;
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
    // A gust process needs a positive correlation time; 0 is refused even without gusts (it means nothing).
    if (auto v = b->number("gust_time_constant_s", kOpt, R::positive())) u.wind.gust_time_constant_s = *v;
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
  if (auto v = r->number("rate_hz", kOpt, R::openClosed(0.0, 100.0))) x.rate_hz = *v;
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
  if (auto v = r->number("latency_s", kOpt, R::nonNegative())) d.latency_s = *v;
  if (const auto* band = r->array("deviation_band", kOpt)) {
    const std::string path = r->pathOf("deviation_band");
    if (band->size() != 2) {
      r->issues().add(path, "must be two quantiles [lo, hi] with 0 < lo < hi < 1");
    } else {
      const auto lo = readNumber((*band)[0], jsonPointerChild(path, std::size_t{0}), r->issues(), R::open(0.0, 1.0));
      const auto hi = readNumber((*band)[1], jsonPointerChild(path, std::size_t{1}), r->issues(), R::open(0.0, 1.0));
      if (lo && hi && !(*lo < *hi)) r->issues().add(path, "must have lo < hi");
      if (lo && hi) d.deviation_band = {*lo, *hi};
    }
  }
  if (auto v = r->integer("deviation_samples", kOpt, R::atLeast(1.0))) d.deviation_samples = static_cast<int>(*v);
  if (auto v = r->number("min_replan_interval_s", kOpt, R::nonNegative())) d.min_replan_interval_s = *v;
  r->finish();
  s.dm = d;
}

void readTruth(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("truth", kOpt);
  if (!r) return;
  TruthSettings t;
  // A relative offset of -1 would leave no battery (or no cooling): the lower end is open.
  constexpr ValueRange kRelative = R::openClosed(-1.0, 1.0);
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
