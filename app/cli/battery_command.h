// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm battery` (docs/formats.md#command-line).
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addBatteryCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
