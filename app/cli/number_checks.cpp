// SPDX-License-Identifier: GPL-3.0-or-later
#include "number_checks.h"

#include <functional>
#include <optional>
#include <string>

#include "io/number_text.h"

namespace pdm::cli {
namespace {

// A check that the option's text is a finite number (io/number_text.h: locale-free) for which `holds`.
CLI::Validator numberCheck(std::function<bool(double)> holds, const std::string& must_be,
                           const std::string& name) {
  return CLI::Validator(
      [holds = std::move(holds), must_be](std::string& text) -> std::string {
        const std::optional<double> v = finiteNumber(text);
        return v && holds(*v) ? std::string() : "must be " + must_be + ", got " + text;
      },
      name, must_be);
}

}  // namespace

CLI::Validator positiveNumber() {
  return numberCheck([](double v) { return v > 0.0; }, "a positive number", "POSITIVE");
}

CLI::Validator nonNegativeNumber() {
  return numberCheck([](double v) { return v >= 0.0; }, "zero or a positive number", "NONNEGATIVE");
}

}  // namespace pdm::cli
