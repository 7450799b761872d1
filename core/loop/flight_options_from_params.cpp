// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/flight_options_from_params.h"

#include <algorithm>
#include <charconv>
#include <limits>

#include "pdm/error.h"
#include "planning/planner_registry.h"

namespace pdm {
namespace {

long loopInteger(const std::string& name, const std::string& value, long max) {
  long v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (value.empty() || ec != std::errc() || end != value.data() + value.size() || v < 1 || v > max)
    throw ConfigurationError(
        name + " must be an integer in [1, " + std::to_string(max) + "] (found '" + value + "')", name);
  return v;
}

}  // namespace

FlightOptions flightOptionsFromParams(const Scenario& scenario, const std::string& planner,
                                      std::optional<double> risk, const NamedValues& params) {
  const PlannerRegistry registry = makePlannerRegistry();
  FlightOptions o;
  DecisionMakerOptions& dm = o.dm;
  dm.planner = planner.empty() ? "beam" : planner;
  if (!registry.find(dm.planner)) {
    std::string known;
    for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigurationError("planner: unknown planner '" + dm.planner + "' (available: " + known + ")",
                             "planner");
  }
  dm.params = registry.paramsFor(dm.planner);
  const UncertaintySettings u = scenario.uncertainty.value_or(UncertaintySettings{});
  dm.risk = risk.value_or(u.risk);
  if (!(dm.risk > 0.0 && dm.risk < 1.0)) throw ConfigurationError("risk must be in (0, 1)", "risk");
  dm.samples = std::min(u.samples, 100);
  for (const auto& [name, value] : params) {
    if (name == "latency") {
      if (value != "wall")
        throw ConfigurationError("latency: the only value is 'wall' (mission-time latency is dm.latency_s)",
                                 "latency");
      o.latency_wall = true;
    } else if (name == "samples") {
      dm.samples = static_cast<int>(loopInteger(name, value, 1000000));
    } else if (name == "band_samples") {
      dm.band_samples = static_cast<int>(loopInteger(name, value, 1000000));
    } else if (name == "max_calls") {
      dm.max_calls = loopInteger(name, value, std::numeric_limits<long>::max());
    } else if (name == "risk_aware") {
      // false: DM plans on the belief's mean alone, no chance constraint (bench loop's deterministic
      // planner); the deviation bands are still predicted on band_samples belief samples.
      if (value != "true" && value != "false")
        throw ConfigurationError("risk_aware must be true or false (found '" + value + "')", "risk_aware");
      dm.risk_aware = value == "true";
    } else {
      try {
        dm.params.set(name, value);
      } catch (const ConfigurationError& e) {
        throw ConfigurationError(name + ": " + e.what() + " (planner " + dm.planner + ")", name);
      }
    }
  }
  return o;
}

}  // namespace pdm
