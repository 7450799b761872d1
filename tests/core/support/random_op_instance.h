// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A random orienteering instance for tests of the LP and its branch and bound against Held-Karp: n points in
// a 100 x 100 square (integer coordinates), point 0 the start with no reward, the others integer scores 1..9
// times `unit`, EUC_2D lengths (the nearest integer). Deterministic given the seed.
#include <cmath>
#include <cstdint>
#include <vector>

#include "mission/seeded_random.h"

namespace pdm::test {

struct RandomOpInstance {
  std::size_t n = 0, end = 0;  // end 0: a cycle
  std::vector<double> reward;  // the start's is 0
  std::vector<double> length;  // n x n, row-major
  double budget = 0.0;
};

inline RandomOpInstance randomOpInstance(std::size_t n, std::size_t end, double budget, double unit,
                                         std::uint64_t seed) {
  SeededRandom rng(seed);
  RandomOpInstance in;
  in.n = n;
  in.end = end;
  in.budget = budget;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = std::floor(rng.uniform(0.0, 100.0));
    y[i] = std::floor(rng.uniform(0.0, 100.0));
    in.reward.push_back(i == 0 ? 0.0 : unit * static_cast<double>(rng.uniformInt(1, 9)));
  }
  in.length.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      in.length[i * n + j] = std::round(std::hypot(x[i] - x[j], y[i] - y[j]));
  return in;
}

}  // namespace pdm::test
