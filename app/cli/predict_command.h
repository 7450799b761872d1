// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm predict` (docs/formats.md#prediction-under-uncertainty-the-command-line): a route's prediction under the scenario's uncertainty.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addPredictCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
