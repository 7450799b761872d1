// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm bench large`: beyond the paper — the bundled 15/20/25-waypoint scenarios and generated ones. For
// each: `exact` with a large budget (the certified optimum, or the best known), the heuristic `beam` with a
// small budget, and PF K = 10; a table of rewards against the best known and times, and anytime curves.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addBenchLargeCommand(CLI::App& bench, CommandContext& ctx);

}  // namespace pdm::cli
