// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A tiny seeded pseudo-random generator (SplitMix64) with the few draws the scenario generator, the PF and
// the uncertainty samples need.
// Written out by hand, not std::*_distribution, so that a seed gives the same numbers with every standard
// library and compiler. A value type; one instance per thread.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace pdm {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1): the top 53 bits as the mantissa.
  double uniform01() { return unitFromBits(next()); }
  // The same of 64 bits already drawn (for a draw that also uses the low bits of one step).
  static double unitFromBits(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Standard normal by Box-Muller (one value per call, two uniforms; u1 in (0, 1] so the log is finite).
  double normal() {
    const double u1 = 1.0 - uniform01();
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  // Uniform integer in [lo, hi] (lo <= hi), by rejection so that no value is favoured.
  long uniformInt(long lo, long hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1u;
    const std::uint64_t limit = span == 0 ? 0 : UINT64_MAX - UINT64_MAX % span;
    std::uint64_t x = next();
    while (span != 0 && x >= limit) x = next();
    return lo + static_cast<long>(span == 0 ? x : x % span);
  }

 private:
  std::uint64_t state_;
};

}  // namespace pdm
