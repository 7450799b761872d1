// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm import` (docs/formats.md): a ground-station mission file (.plan, .waypoints) becomes a pdm
// scenario. Registers a subcommand whose callback sets CommandContext::exit_code.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addImportCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
