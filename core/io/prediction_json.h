// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one writer of a prediction's JSON object
// (docs/formats.md#prediction-under-uncertainty-the-command-line, `pdm predict --json` and the public API's
// toJson(Prediction)), keys in the order the command line prints. Templates because the same keys are written
// from the core's PredictionSummary / PointOfNoReturn and from their public mirrors (include/pdm/predict.h,
// pdm/values.h), whose fields have the same names. Pure.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace pdm {

// null, {"always": true} or {"t_s", "x_m", "y_m"} of a point of no return (either PointOfNoReturn).
template <typename J, typename NoReturn>
[[nodiscard]] J pointOfNoReturnJson(const NoReturn& p) {
  switch (p.kind) {
    case NoReturn::Kind::Never:
      return J(nullptr);
    case NoReturn::Kind::Always:
      return J{{"always", true}};
    case NoReturn::Kind::At:
      return J{{"t_s", p.t_s}, {"x_m", p.x_m}, {"y_m", p.y_m}};
  }
  return J(nullptr);
}

// {mean, p5, p50, p95} of either Summary.
template <typename S>
[[nodiscard]] nlohmann::ordered_json summaryJson(const S& s) {
  return {{"mean", s.mean}, {"p5", s.p5}, {"p50", s.p50}, {"p95", s.p95}};
}

// The statistics of a prediction (a PredictionSummary or a public Prediction); `method` is "mc" or "ut" (only
// Monte Carlo has failure reasons). Callers append their own keys (route, point_of_no_return).
template <typename P>
[[nodiscard]] nlohmann::ordered_json predictionJson(const P& p, std::string_view method) {
  using J = nlohmann::ordered_json;
  auto orNull = [](const auto& v) { return v ? J(*v) : J(nullptr); };
  J j;
  j["method"] = std::string(method);
  j["samples"] = p.samples;
  j["seed"] = p.seed;
  j["risk"] = p.risk;
  j["failures"] = orNull(p.failures);
  j["allowed"] = orNull(p.allowed);
  j["p_failure"] = orNull(p.p_failure);
  j["p_failure_upper"] = orNull(p.p_failure_upper);
  if (method == "mc") {
    J reasons = J::object();
    for (const auto& [reason, count] : p.failure_reasons) reasons[reason] = count;
    j["failure_reasons"] = reasons;
  } else {
    j["failure_reasons"] = nullptr;
  }
  j["reward"] = summaryJson(p.reward);
  j["reward_collected"] = summaryJson(p.reward_collected);
  j["soc_end"] = summaryJson(p.soc_end);
  j["max_motor_temp_c"] = summaryJson(p.max_motor_temp_c);
  j["duration_s"] = summaryJson(p.duration_s);
  j["energy_index_end"] = summaryJson(p.energy_index_end);
  j["health_index_end"] = summaryJson(p.health_index_end);
  j["margin"] = summaryJson(p.margin);
  j["failure_time_s"] = p.failure_time_s ? summaryJson(*p.failure_time_s) : J(nullptr);
  j["wall_s"] = p.wall_s;
  j["threads"] = p.threads;
  return j;
}

}  // namespace pdm
