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

std::string ValueRange::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return "must be in " + std::string(lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return std::string("must be ") + (lo_open ? "> " : ">= ") + formatNumber(lo);
  if (has_hi) return std::string("must be ") + (hi_open ? "< " : "<= ") + formatNumber(hi);
  return "must be finite";
}

}  // namespace pdm
