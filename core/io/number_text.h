// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Number text for the files other programs read (route export, CSV): always '.' as the decimal point and no
// digit grouping, whatever the C or C++ locale, because std::to_chars and std::from_chars ignore both (the
// command line's Qt figures set the C locale from the environment). Stateless, thread-safe.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pdm {

// Shortest text that reads back to the same double, without an exponent for 1e-6 <= |v| < 1e16 ("12.5",
// "0", "-3", "800000", "1e-07").
std::string shortestNumber(double v);
// Exactly `decimals` digits after the point ("37.08600000"); never "-0.000".
std::string fixedNumber(double v, int decimals);
// Decimal digits of an integer ("12", "-3").
std::string integerText(long long v);
// Waypoint ids joined by `separator`: "4,8,1" as --route takes them, or "4 → 8 → 1" for people.
std::string idListText(const std::vector<int>& ids, std::string_view separator = ",");
// The whole text as a finite number ("0.5", "-3", "1e-9"); nullopt when any of it is not one, or for
// "inf", "nan" and numbers beyond a double.
std::optional<double> finiteNumber(std::string_view text);

}  // namespace pdm
