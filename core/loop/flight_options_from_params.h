// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The options of a rehearsed flight from what a user names, one reading for `pdm fly`, `pdm campaign`
// (app/cli/flight_arguments.cpp) and pdm::api::fly (core/api/fly.cpp): the decision maker's planner
// (default beam), its risk (default the scenario's uncertainty.risk), and NAME=VALUE pairs split between
// the loop's own (samples, band_samples, max_calls, latency, risk_aware; docs/mission_loop.md) and the
// planner's parameters. Pure; throws ConfigurationError whose where() is "planner", "risk" or the pair's
// name, and whose message begins with that name.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "loop/flight_runner.h"
#include "mission/scenario.h"

namespace pdm {

using NamedValues = std::vector<std::pair<std::string, std::string>>;

[[nodiscard]] FlightOptions flightOptionsFromParams(const Scenario& scenario, const std::string& planner,
                                                    std::optional<double> risk, const NamedValues& params);

}  // namespace pdm
