// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/mission_blocks_writer.h"

#include "io/json_pretty_writer.h"

namespace pdm {

using J = nlohmann::ordered_json;

J environmentJson(const Environment& e) {
  J j = J::object();
  if (e.wind) j["wind"] = {{"speed_mps", jsonNumber(e.wind->speed_mps)}, {"from_deg", jsonNumber(e.wind->from_deg)}};
  if (e.ambient_temp_c) j["ambient_temp_c"] = jsonNumber(*e.ambient_temp_c);
  return j;
}

J uncertaintyJson(const UncertaintySettings& u) {
  J j = J::object();
  j["samples"] = u.samples;
  j["risk"] = jsonNumber(u.risk);
  j["initial_state"] = {{"soc_sigma", jsonNumber(u.initial_state.soc_sigma)},
                        {"battery_temp_sigma_c", jsonNumber(u.initial_state.battery_temp_sigma_c)},
                        {"motor_temp_sigma_c", jsonNumber(u.initial_state.motor_temp_sigma_c)}};
  J fault = J::object();
  fault["efficiency_sigma"] = jsonNumber(u.fault.efficiency_sigma);
  if (u.fault.growth_per_min_mean) fault["growth_per_min_mean"] = jsonNumber(*u.fault.growth_per_min_mean);
  fault["growth_per_min_sigma"] = jsonNumber(u.fault.growth_per_min_sigma);
  j["fault"] = std::move(fault);
  j["battery"] = {{"capacity_rel_sigma", jsonNumber(u.battery.capacity_rel_sigma)},
                  {"resistance_rel_sigma", jsonNumber(u.battery.resistance_rel_sigma)}};
  j["motor"] = {{"heat_transfer_rel_sigma", jsonNumber(u.motor.heat_transfer_rel_sigma)}};
  j["wind"] = {{"speed_sigma_mps", jsonNumber(u.wind.speed_sigma_mps)},
               {"direction_sigma_deg", jsonNumber(u.wind.direction_sigma_deg)},
               {"gust_sigma_mps", jsonNumber(u.wind.gust_sigma_mps)},
               {"gust_time_constant_s", jsonNumber(u.wind.gust_time_constant_s)}};
  j["ambient"] = {{"temp_sigma_c", jsonNumber(u.ambient.temp_sigma_c)}};
  j["process_noise"] = {{"soc_per_sqrt_s", jsonNumber(u.process_noise.soc_per_sqrt_s)},
                        {"temp_c_per_sqrt_s", jsonNumber(u.process_noise.temp_c_per_sqrt_s)}};
  return j;
}

J sensorsJson(const SensorSettings& s) {
  return {{"rate_hz", jsonNumber(s.rate_hz)},
          {"voltage_sigma_v", jsonNumber(s.voltage_sigma_v)},
          {"current_sigma_a", jsonNumber(s.current_sigma_a)},
          {"temp_sigma_c", jsonNumber(s.temp_sigma_c)},
          {"position_sigma_m", jsonNumber(s.position_sigma_m)},
          {"airspeed_sigma_mps", jsonNumber(s.airspeed_sigma_mps)}};
}

J dmJson(const DmSettings& d) {
  return {{"latency_s", jsonNumber(d.latency_s)},
          {"deviation_band", J::array({jsonNumber(d.deviation_band[0]), jsonNumber(d.deviation_band[1])})},
          {"deviation_samples", d.deviation_samples},
          {"min_replan_interval_s", jsonNumber(d.min_replan_interval_s)}};
}

J truthJson(const TruthSettings& t) {
  J j = J::object();
  J battery = J::object();
  if (t.capacity_rel) battery["capacity_rel"] = jsonNumber(*t.capacity_rel);
  if (t.resistance_rel) battery["resistance_rel"] = jsonNumber(*t.resistance_rel);
  if (!battery.empty()) j["battery"] = std::move(battery);
  if (t.heat_transfer_rel) j["motor"] = {{"heat_transfer_rel", jsonNumber(*t.heat_transfer_rel)}};
  return j;
}

}  // namespace pdm
