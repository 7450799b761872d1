// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm bench battery [--data DIR] [--out DIR]` (docs/battery.md, docs/benchmarks.md): the battery fit and
// the aging forecast held against measured cells laid out like NASA's PCoE records: the bundled cell
// against the fit of cycle 1 on later cycles, the fit of cycle k with the aging forecast's capacity and the
// per-cycle fits' resistance trend against cycle k + 25, the aging forecast from 40, 60 and 80 cycles
// against what happened, and each fit's time and evaluations; battery_tables.md / .csv and PNG figures.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addBenchBatteryCommand(CLI::App& bench, CommandContext& ctx);

}  // namespace pdm::cli
