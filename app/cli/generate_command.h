// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm generate --waypoints N --seed S -o SCENARIO` (FORMATS.md section 3): a seeded random scenario.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addGenerateCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
