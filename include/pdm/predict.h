// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A route predicted under the scenario's uncertainty (`pdm predict`, docs/uncertainty.md): Monte Carlo over
// N samples (P(failure) with its one-sided 95 % Clopper-Pearson bound, percentiles of the outcomes, banded
// curves) or the unscented transform (means and spreads, no failure probability). The report carries the
// keys of `predict --json`; the curves the columns of `predict --csv`. Results depend on (scenario, route,
// seed, samples) only, never on the thread count.
#include <cstdint>
#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "pdm/export.h"
#include "pdm/scenario.h"
#include "pdm/values.h"

namespace pdm::api {

struct PDM_API PredictRequest {
  Scenario scenario;
  std::vector<int> route;      // after the fault, ending at home; empty: the initial route from take-off
  std::optional<int> samples;  // N in [1, 1000000]; default uncertainty.samples
  std::optional<std::uint64_t> seed;  // default simulation.seed
  std::string method = "mc";          // "mc" (Monte Carlo) or "ut" (unscented transform)
  std::optional<double> risk;         // in (0, 1); default uncertainty.risk
  int threads = 0;                    // 0: the machine's
  bool curves = false;                // build the banded curves (Prediction::curves)
  bool no_return = false;             // the point of no return at the risk ("mc" only; a search per sample)
  std::stop_token stop;               // cancels: predict() then throws pdm::Cancelled

  // Throws pdm::ConfigurationError naming the first field that breaks its rule.
  void validate() const;
};

struct Prediction {
  std::string method;
  int samples = 0;
  std::uint64_t seed = 0;
  double risk = 0.05;
  std::optional<int> failures, allowed;              // Monte Carlo only
  std::optional<double> p_failure, p_failure_upper;  // Monte Carlo only
  std::map<std::string, int> failure_reasons;        // Monte Carlo only
  Summary reward, reward_collected, soc_end, max_motor_temp_c, duration_s, energy_index_end, health_index_end,
      margin;
  std::optional<Summary> failure_time_s;  // over the failed samples
  double wall_s = 0.0;
  int threads = 1;
  bool within_risk = true;  // failures <= allowed (Monte Carlo), the centre point gets home (unscented)
  // With curves: t_s, then soc_p5, soc_p50, soc_p95, soc_mean, voltage_v_p5, ... and alive_fraction.
  Table curves;
  std::optional<PointOfNoReturn> point_of_no_return;  // with no_return
};

[[nodiscard]] PDM_API Prediction predict(const PredictRequest& request);

// The JSON object of `pdm predict --json`.
[[nodiscard]] PDM_API std::string toJson(const Prediction& prediction, int indent = 2);

}  // namespace pdm::api
