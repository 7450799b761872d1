// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/number_text.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace pdm {

std::string shortestNumber(double v) {
  if (v == 0.0) return "0";  // and -0
  char buf[64];
  // Plain digits where people expect them ("800000", not the shorter "8e+05"); exponents only far out.
  const double a = std::abs(v);
  const auto format = a >= 1e-6 && a < 1e16 ? std::chars_format::fixed : std::chars_format::general;
  const auto r = std::to_chars(buf, buf + sizeof buf, v, format);
  return std::string(buf, r.ptr);
}

std::string fixedNumber(double v, int decimals) {
  char buf[400];  // 1e308 with its digits fits
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) return shortestNumber(v);
  std::string s(buf, r.ptr);
  // A tiny negative value rounds to "-0.000..."; write it as zero.
  if (!s.empty() && s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string integerText(long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string idListText(const std::vector<int>& ids, std::string_view separator) {
  std::string s;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i > 0) s += separator;
    s += integerText(ids[i]);
  }
  return s;
}

std::optional<double> finiteNumber(std::string_view text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

}  // namespace pdm
