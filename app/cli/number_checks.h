// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Checks of numeric options with messages a user can read: CLI11's own PositiveNumber names its range up to
// the largest double, some 300 digits ("Value 0 not in range 0.000000 to 1797693...").
#include <CLI/CLI.hpp>

namespace pdm::cli {

// "--time-limit: must be a positive number, got 0"; shown as POSITIVE in --help.
[[nodiscard]] CLI::Validator positiveNumber();
// "--long-legs: must be zero or a positive number, got -1"; shown as NONNEGATIVE in --help.
[[nodiscard]] CLI::Validator nonNegativeNumber();

}  // namespace pdm::cli
