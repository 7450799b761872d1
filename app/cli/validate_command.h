// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm validate` (docs/formats.md#command-line).
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addValidateCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
