// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm bench loop` (issue 11, item 6): the mission loop measured on paper-10 and random-20wp-s1, each with
// the uncertainty preset of scenarios/paper-10wp-uncertain.json, over --runs truth seeds: DX's detection
// delay (median, p95), isolation accuracy, false alarms on as many healthy flights, SoC and efficiency
// estimation errors, and the closed loop against --open-loop and against the deterministic planner: P(home)
// with its lower bound and mean reward on the same seeds. loop_tables.md / .csv and loop_detection_delay.png.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addBenchLoopCommand(CLI::App& bench, CommandContext& ctx);

}  // namespace pdm::cli
