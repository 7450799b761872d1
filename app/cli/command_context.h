// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What every pdm subcommand shares: the exit code it leaves (docs/formats.md#command-line: 0 success, 1 the work
// failed, 2 bad usage or bad input) and a guard that turns an escaped exception into exit code 2.
#include <exception>
#include <iostream>

namespace pdm::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

struct CommandContext {
  int exit_code = kExitOk;
};

// Runs a subcommand body; a configuration error that escapes it is reported on stderr with exit code 2.
template <typename Body>
void runGuarded(CommandContext& ctx, const char* command, Body&& body) {
  try {
    ctx.exit_code = body();
  } catch (const std::exception& e) {
    std::cerr << "pdm " << command << ": " << e.what() << "\n";
    ctx.exit_code = kExitBadInput;
  }
}

}  // namespace pdm::cli
