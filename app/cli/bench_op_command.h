// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm bench op DIR`: the planners against the orienteering literature (docs/benchmarks.md). Every planner of
// the registry (or --planners) on every instance a references table of DIR names (bench_op_references.h),
// on the kinematic vehicle, once each for the longest of --budgets seconds, one run at a time with the whole
// machine; the best score each had after each budget as a fraction of the reference; exact's proofs and
// times; every final route re-checked against the instance's own distances (io/op_route_check.h: a route
// that fails scores 0); time-to-99 % of the reference against the number of nodes; tables (op_tables.md,
// .csv), the routes (op_routes.csv) and PNGs.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addBenchOpCommand(CLI::App& bench, CommandContext& ctx);

}  // namespace pdm::cli
