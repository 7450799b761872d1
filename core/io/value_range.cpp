// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/value_range.h"

#include <cmath>
#include <cstdio>

namespace pdm {

std::string formatNumber(double v) {
  char buf[64];
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string ValueRange::text(const std::function<std::string(double)>& number) const {
  const auto write = [&](double v) { return number ? number(v) : formatNumber(v); };
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string(lo_open ? "(" : "[") + write(lo) + ", " + write(hi) + (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + write(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + write(hi);
  return "finite";
}

std::string ValueRange::describe() const {
  const bool bounded = std::isfinite(lo) && std::isfinite(hi);
  return (bounded ? "must be in " : "must be ") + text();
}

}  // namespace pdm
