// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm bench risk` (issue 10, docs/formats.md#prediction-under-uncertainty-the-command-line): why uncertainty matters. On paper-07..10 and the
// bundled 15/20/25-waypoint scenarios, each with the uncertainty preset of scenarios/paper-10wp-uncertain.json
// (the paper's fault with its efficiency uncertain, the belief, battery and cooling uncertain, mild wind):
// the deterministic optimum's out-of-sample P(failure), beside the risk-aware optimum's reward and
// P(failure) with bounds at risk 0.01 / 0.05 / 0.1; risk_tables.md / .csv and risk_frontier.png.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addBenchRiskCommand(CLI::App& bench, CommandContext& ctx);

}  // namespace pdm::cli
