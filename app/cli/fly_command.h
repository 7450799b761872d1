// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm fly` (FORMATS.md section 6): one rehearsed mission of the loop.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addFlyCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
