// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm battery fit MEASURED.csv... -o CELL.json` (docs/battery.md, docs/battery.md): identifies a cell
// from measured discharges with the Ceres fit of core/identification and writes the cell file.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

// Adds `fit` under `battery`; returns it so that the parent can tell whether it ran.
CLI::App* addBatteryFitCommand(CLI::App& battery, CommandContext& ctx);

}  // namespace pdm::cli
