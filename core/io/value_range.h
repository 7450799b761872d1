// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The allowed interval of a numeric file value, each end open or closed or unbounded, with the rule text a
// loader reports ("must be > 0", "must be in (0, 1]"). A literal type so that parameter tables are constexpr.
#include <functional>
#include <limits>
#include <string>

namespace pdm {

struct ValueRange {
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;

  static constexpr ValueRange any() { return {}; }
  static constexpr ValueRange above(double lo) { return {lo, kInf, true, false}; }     // (lo, inf)
  static constexpr ValueRange atLeast(double lo) { return {lo, kInf, false, false}; }  // [lo, inf)
  static constexpr ValueRange positive() { return above(0.0); }
  static constexpr ValueRange nonNegative() { return atLeast(0.0); }
  static constexpr ValueRange closed(double lo, double hi) { return {lo, hi, false, false}; }
  static constexpr ValueRange openClosed(double lo, double hi) { return {lo, hi, true, false}; }
  static constexpr ValueRange open(double lo, double hi) { return {lo, hi, true, true}; }
  static constexpr ValueRange fraction() { return openClosed(0.0, 1.0); }  // efficiencies, SoC: (0, 1]

  [[nodiscard]] constexpr bool contains(double v) const {
    const bool lo_ok = lo_open ? v > lo : v >= lo;
    const bool hi_ok = hi_open ? v < hi : v <= hi;
    return lo_ok && hi_ok;
  }
  // "must be > 0", "must be >= 0", "must be <= 60", "must be in (0, 1]".
  [[nodiscard]] std::string describe() const;
  // The interval alone: "> 0", ">= 0", "<= 60", "(0, 1]", "finite"; `number` writes each end (e.g. with a
  // unit), formatNumber when not given.
  [[nodiscard]] std::string text(const std::function<std::string(double)>& number = {}) const;
};

// A number as a person writes it in a message: integers without a decimal point, others in %g form.
std::string formatNumber(double v);

}  // namespace pdm
