// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A constant-current discharge of one battery to end of discharge (`pdm battery`, the Daigle et al. circuit
// model, docs/simulator.md): one discharge with its curve (the columns of `battery --csv`), or N discharges
// from a Gaussian initial state of charge with the quantiles of their end-of-discharge times. A pure
// function. Units: A, s, V; SoC a fraction.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "pdm/export.h"
#include "pdm/values.h"

namespace pdm::api {

struct PDM_API BatteryRequest {
  double current_a = 0.0;  // > 0, discharging
  double dt_s = 1.0;       // sample period, in (0, 3600]
  // Battery parameters laid over the default cell, named as `battery --params` (qMax, Rs, VEOD, ...).
  std::map<std::string, double> params;
  std::optional<double> initial_soc;  // in (0, 1]; default 1
  std::optional<int> samples;         // with soc_sigma: N discharges in [1, 100000]
  std::optional<double> soc_sigma;    // standard deviation of the initial SoC, >= 0
  std::uint64_t seed = 1;

  // Throws pdm::ConfigurationError naming the field or the battery parameter.
  void validate() const;
};

struct BatteryReport {
  bool reached_eod = false;     // one discharge: end of discharge within 1e6 s
  std::optional<double> eod_s;  // one discharge: its time
  Table curve;                  // one discharge: t_s, voltage_v, soc
  // With samples:
  int samples = 0;
  std::uint64_t seed = 1;
  std::optional<Summary> eod_summary;  // over those that reached end of discharge
  int not_reached = 0;
};

[[nodiscard]] PDM_API BatteryReport battery(const BatteryRequest& request);

// The JSON object of `pdm battery --json`.
[[nodiscard]] PDM_API std::string toJson(const BatteryReport& report, int indent = 2);

}  // namespace pdm::api
