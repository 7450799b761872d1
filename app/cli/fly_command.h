// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm fly` (docs/formats.md#flights-and-campaigns): one rehearsed mission of the loop.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addFlyCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
