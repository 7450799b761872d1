// SPDX-License-Identifier: GPL-3.0-or-later
// pdm::api::battery: the discharges of `pdm battery` (app/cli/battery_command.cpp).
#include "pdm/battery.h"

#include <cmath>

#include "api/api_support.h"
#include "model/battery_param_names.h"
#include "pdm/error.h"
#include "sim/battery_discharge.h"
#include "uncertainty/sample_statistics.h"
#include "uncertainty/sampled_discharge.h"

namespace pdm::api {
namespace {

// The default cell with the request's values laid over it, each checked against the parameter table.
BatteryParams cellParams(const std::map<std::string, double>& values) {
  BatteryParams params = BatteryParams::defaultCell();
  for (const auto& [key, value] : values) {
    const BatteryParamName* entry = findBatteryParam(key);
    if (!entry)
      throw ConfigurationError(
          "unknown battery parameter \"" + key + "\" (known: " + batteryParamNameList() + ")", key);
    if (auto error = checkBatteryParam(*entry, value); !error.empty()) throw ConfigurationError(error, key);
    params.*entry->member = value;
  }
  if (auto error = checkBatteryParams(params); !error.empty()) throw ConfigurationError(error, "params");
  return params;
}

}  // namespace

void BatteryRequest::validate() const {
  require(std::isfinite(current_a) && current_a > 0.0, "current_a",
          "must be a finite number > 0 (amperes, discharging)");
  require(std::isfinite(dt_s) && dt_s > 0.0 && dt_s <= 3600.0, "dt_s", "must be in (0, 3600] seconds");
  if (initial_soc) require(*initial_soc > 0.0 && *initial_soc <= 1.0, "initial_soc", "must be in (0, 1]");
  require(samples.has_value() == soc_sigma.has_value(), "samples", "and soc_sigma go together");
  if (samples) require(*samples >= 1 && *samples <= 100000, "samples", "must be in [1, 100000]");
  if (soc_sigma) require(std::isfinite(*soc_sigma) && *soc_sigma >= 0.0, "soc_sigma", "must be >= 0");
}

BatteryReport battery(const BatteryRequest& req) {
  req.validate();
  const BatteryParams params = cellParams(req.params);
  DischargeOptions options;
  options.current_a = req.current_a;
  options.dt_s = req.dt_s;
  if (req.initial_soc) options.initial_soc = *req.initial_soc;
  BatteryReport out;
  if (req.samples) {
    const SampledDischarge d = sampledDischarge(params, options, *req.soc_sigma, *req.samples, req.seed);
    out.samples = *req.samples;
    out.seed = req.seed;
    out.not_reached = d.not_reached;
    if (const auto s = summarize(d.eod_s))
      out.eod_summary = Summary{s->mean, s->p5, s->p25, s->p50, s->p75, s->p95};
    return out;
  }
  const DischargeResult r = simulateConstantCurrentDischarge(params, options);
  out.reached_eod = r.reached_eod;
  if (r.reached_eod) out.eod_s = r.eod_time_s;
  out.curve.names = {"t_s", "voltage_v", "soc"};
  out.curve.columns.assign(3, std::vector<double>(r.samples.size()));
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    out.curve.columns[0][k] = r.samples[k].t_s;
    out.curve.columns[1][k] = r.samples[k].voltage_v;
    out.curve.columns[2][k] = r.samples[k].soc;
  }
  return out;
}

}  // namespace pdm::api
