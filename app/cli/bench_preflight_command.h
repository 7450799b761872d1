// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm bench preflight`: planning before take-off (docs/planning.md section 8) on the bundled preflight-*
// scenarios. For each: the best known reward (the best of `exact` and `alns` run for --long seconds and of
// every heuristic's longest budget), exact's status, time and legs, and every heuristic of the registry at
// each --budgets time as a fraction of the best known; tables (preflight_tables.md, .csv) and anytime curves
// (best reward against seconds, PNG). The long runs share the threads; the timed heuristic runs go one at a
// time, so that each has the whole machine (alns uses every thread).
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addBenchPreflightCommand(CLI::App& bench, CommandContext& ctx);

}  // namespace pdm::cli
