// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm bench paper` (docs/formats.md#command-line): Tables 2-5 and Figures 4-5 of the paper, ours beside theirs,
// and anytime curves.
#include <CLI/CLI.hpp>

#include "command_context.h"

namespace pdm::cli {

void addBenchCommand(CLI::App& app, CommandContext& ctx);

}  // namespace pdm::cli
