// SPDX-License-Identifier: GPL-3.0-or-later
// Placeholder until the subcommand lands.
#include "validate_command.h"

namespace pdm::cli {

void addValidateCommand(CLI::App& app, CommandContext& ctx) {
  auto* sub = app.add_subcommand("validate", "not implemented yet");
  sub->callback([&ctx] { ctx.exit_code = kExitBadInput; });
}

}  // namespace pdm::cli
