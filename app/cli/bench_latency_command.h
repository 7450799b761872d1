// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm bench latency` (issue 21): whether a risk-aware replanning fits the decision maker's 2 s. On
// paper-10, random-15/20/25 and generated 20-waypoint scenarios with the uncertainty preset of
// scenarios/paper-10wp-uncertain.json: beam at its defaults and exact, at risk 0.05 on 100 planning samples,
// each on today's path (the reference evaluation and numerics of before issue 21) and on the new one in the
// same run, with wall and CPU time, route, reward and failures; the cost of a sample with gusts and process
// noise against a calm one; the simulator per leg and per uncached call. latency_tables.md / .csv
// (the replanning) and latency_costs.csv (the costs).
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addBenchLatencyCommand(CLI::App& bench, CommandContext& ctx);

}  // namespace pdm::cli
