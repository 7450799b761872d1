// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm battery aging HISTORY.csv --train N --eol AH` (docs/battery.md, docs/battery.md): the capacity
// forecast with its band and the end-of-life cycle from the first N cycles of a capacity history.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

// Adds `aging` under `battery`; returns it so that the parent can tell whether it ran.
CLI::App* addBatteryAgingCommand(CLI::App& battery, CommandContext& ctx);

}  // namespace pdm::cli
