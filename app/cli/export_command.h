// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm export` (docs/formats.md): the route to fly after the fault as a ground-station file, with
// the simulator's predictions in the CSV. Registers a subcommand whose callback sets
// CommandContext::exit_code.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addExportCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
