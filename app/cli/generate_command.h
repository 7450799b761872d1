// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm generate --waypoints N --seed S -o SCENARIO` (docs/formats.md#command-line): a seeded random scenario.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addGenerateCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
