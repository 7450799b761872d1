// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm bench fences`: what geofences and rally points cost and buy on paper-10 (docs/benchmarks.md,
// "Geofences and rally points"). Paper-10 as it is; with a no-fly circle over the middle of the longest
// leg of its optimum (clear of every waypoint, margin 50 m); the bundled paper-10wp-fenced; and the severe
// fault (motor 2 at 0.05) without and with a field 600 m from the fault point. For each: the planner's
// reward, route, the predicted energy of the route (Wh), calls, legs and the median planning time over
// --runs runs, all in one run of the command so that the time ratios compare like with like.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addBenchFencesCommand(CLI::App& bench, CommandContext& ctx);

}  // namespace pdm::cli
