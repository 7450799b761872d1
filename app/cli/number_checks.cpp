// SPDX-License-Identifier: GPL-3.0-or-later
#include "number_checks.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace pdm::cli {
namespace {

// The whole text as a finite number; false when any of it is not one.
bool parseNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

}  // namespace

CLI::Validator positiveNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        return parseNumber(text, v) && v > 0.0 ? std::string() : "must be a positive number, got " + text;
      },
      "POSITIVE", "positive number");
}

CLI::Validator nonNegativeNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        return parseNumber(text, v) && v >= 0.0 ? std::string() : "must be zero or a positive number, got " + text;
      },
      "NONNEGATIVE", "non-negative number");
}

}  // namespace pdm::cli
