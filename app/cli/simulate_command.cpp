// SPDX-License-Identifier: GPL-3.0-or-later
// Placeholder until the subcommand lands.
#include "simulate_command.h"

namespace pdm::cli {

void addSimulateCommand(CLI::App& app, CommandContext& ctx) {
  auto* sub = app.add_subcommand("simulate", "not implemented yet");
  sub->callback([&ctx] { ctx.exit_code = kExitBadInput; });
}

}  // namespace pdm::cli
