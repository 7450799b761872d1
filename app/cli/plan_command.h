// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm plan` (FORMATS.md section 3).
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addPlanCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
