// SPDX-License-Identifier: GPL-3.0-or-later
// The rounded capacity cut (planning/orienteering_rounded_capacity.h) never cuts off a path that fits: on
// small random instances (EUC_2D lengths, paths to another end and cycles) and on a diagonal lattice (where
// parity makes the walks' count tight), the cut the separation returns for random fractional arc values
// (the tolerance so low that it is always returned) holds for every simple path from the start to the end
// within the capacity, enumerated by depth-first search. On the lattice the count of arcs is capped at the
// most arcs a path that fits has, below the capacity's rounding. Deterministic: no clock, no threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mission/seeded_random.h"
#include "planning/orienteering_rounded_capacity.h"

namespace pdm {
namespace {

struct RoundedInstance {
  std::size_t n = 0, start = 0, end = 1;
  std::vector<double> cost, shortest;  // n x n
  double capacity = 0.0;
};

void closeUnderShortestPaths(RoundedInstance& in) {
  const std::size_t n = in.n;
  in.shortest = in.cost;
  for (std::size_t i = 0; i < n; ++i) in.shortest[i * n + i] = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        in.shortest[i * n + j] =
            std::min(in.shortest[i * n + j], in.shortest[i * n + k] + in.shortest[k * n + j]);
}

RoundedInstance pointsInstance(const std::vector<double>& x, const std::vector<double>& y, std::size_t end,
                               double capacity, bool round) {
  RoundedInstance in;
  in.n = x.size();
  in.end = end;
  in.capacity = capacity;
  in.cost.assign(in.n * in.n, 0.0);
  for (std::size_t i = 0; i < in.n; ++i)
    for (std::size_t j = 0; j < in.n; ++j) {
      const double d = std::hypot(x[i] - x[j], y[i] - y[j]);
      in.cost[i * in.n + j] = round ? std::round(d) : d;
    }
  closeUnderShortestPaths(in);
  return in;
}

// Every simple path start -> ... -> end (a cycle when they coincide) within the capacity, as arc lists.
void enumeratePaths(const RoundedInstance& in, std::size_t at, double spent, std::vector<char>& seen,
                    std::vector<std::size_t>& arcs, std::vector<std::vector<std::size_t>>& out) {
  const std::size_t n = in.n;
  for (std::size_t j = 0; j < n; ++j) {
    if (j == at) continue;
    const double c = spent + in.cost[at * n + j];
    if (c > in.capacity) continue;
    if (j == in.end) {
      arcs.push_back(at * n + j);
      out.push_back(arcs);
      arcs.pop_back();
      continue;
    }
    if (seen[j] || j == in.start) continue;
    seen[j] = 1;
    arcs.push_back(at * n + j);
    enumeratePaths(in, j, c, seen, arcs, out);
    arcs.pop_back();
    seen[j] = 0;
  }
}

std::vector<std::vector<std::size_t>> feasiblePaths(const RoundedInstance& in) {
  std::vector<char> seen(in.n, 0);
  std::vector<std::size_t> arcs;
  std::vector<std::vector<std::size_t>> out;
  enumeratePaths(in, in.start, 0.0, seen, arcs, out);
  return out;
}

// Random fractional arc values on a random support (so that the separation's multipliers vary).
std::vector<double> randomArcValues(std::size_t n, SeededRandom& rng) {
  std::vector<double> x(n * n, 0.0);
  for (std::size_t a = 0; a < n * n; ++a)
    if (a / n != a % n && rng.uniform(0.0, 1.0) < 0.4) x[a] = rng.uniform(0.0, 1.0);
  return x;
}

// Checks every candidate cut for `in` on `trials` random arc values against every feasible path; returns
// how many cuts were checked.
std::size_t checkCuts(const RoundedInstance& in, SeededRandom& rng, int trials) {
  const std::vector<std::vector<std::size_t>> paths = feasiblePaths(in);
  EXPECT_FALSE(paths.empty());
  const std::vector<char> in_lp(in.n * in.n, 1);
  std::size_t checked = 0;
  for (int t = 0; t < trials; ++t) {
    const std::vector<double> x = randomArcValues(in.n, rng);
    const std::vector<RoundedCapacityCut> cuts =
        separateRoundedCapacity(in.n, x, in_lp, in.cost, in.shortest, in.start, in.end, in.capacity,
                                -std::numeric_limits<double>::infinity(), 100000);
    for (const RoundedCapacityCut& cut : cuts) {
      std::vector<double> coefficient(in.n * in.n, 0.0);
      for (const auto& [a, k] : cut.terms) {
        EXPECT_EQ(k, std::floor(k));  // whole coefficients: the rounding is what makes the cut
        coefficient[a] = k;
      }
      for (const std::vector<std::size_t>& path : paths) {
        double lhs = 0.0;
        for (std::size_t a : path) lhs += coefficient[a];
        EXPECT_LE(lhs, cut.rhs) << "a cut with " << cut.terms.size() << " terms cuts off a path of "
                                << path.size() << " arcs";
      }
      ++checked;
    }
  }
  return checked;
}

}  // namespace

TEST(OrienteeringRoundedCapacity, NoCutCutsOffAPathThatFitsOnRandomInstances) {
  std::size_t checked = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    SeededRandom rng(seed);
    const std::size_t n = 7 + seed % 2;
    std::vector<double> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = std::floor(rng.uniform(0.0, 100.0));
      y[i] = std::floor(rng.uniform(0.0, 100.0));
    }
    const std::size_t end = seed % 3 == 0 ? 0 : 1;  // every third a cycle
    RoundedInstance in = pointsInstance(x, y, end, 0.0, seed % 2 == 0);
    // A capacity between the shortest route through one point and the longest tour: some paths fit.
    in.capacity = in.shortest[in.start * n + end] + rng.uniform(60.0, 180.0);
    if (end == 0) in.capacity = rng.uniform(120.0, 260.0);
    checked += checkCuts(in, rng, 6);
  }
  EXPECT_GE(checked, 30u);  // the separation did return cuts to check (one per call at most)
}

TEST(OrienteeringRoundedCapacity, CountOfArcsIsCappedByParityOnALattice) {
  // A diamond lattice like Chao's: start (0, -3), end (0, 3), the points with x + y odd in between; the
  // diagonal step costs sqrt 2. Within 10 the capacity alone allows 7.07 diagonal steps, but 7 arcs of
  // any kind cost at least 10.49 (six diagonals and a sideways 2: parity), so a path has at most 6.
  std::vector<double> x{0, 0}, y{-3, 3};
  for (int py = -2; py <= 2; ++py)
    for (int px = -2; px <= 2; ++px)
      if ((px + py + 3) % 2 == 0 && std::abs(px) + std::abs(py) <= 3) {
        x.push_back(px);
        y.push_back(py);
      }
  RoundedInstance in = pointsInstance(x, y, 1, 10.0, false);
  std::size_t most = 0;
  for (const auto& path : feasiblePaths(in)) most = std::max(most, path.size());
  EXPECT_EQ(most, 6u);
  EXPECT_EQ(std::floor(in.capacity / std::sqrt(2.0)), 7.0);  // what rounding the capacity row alone gives
  // x: 7.5 arcs' worth spread over the arcs some path may fly, so the count cut fires.
  const std::size_t n = in.n;
  std::vector<double> value(n * n, 0.0);
  std::size_t flyable = 0;
  const auto onSomePath = [&](std::size_t a) {
    const std::size_t i = a / n, j = a % n;
    return i != j && j != in.start && i != in.end &&
           in.shortest[in.start * n + i] + in.cost[a] + in.shortest[j * n + in.end] <= in.capacity;
  };
  for (std::size_t a = 0; a < n * n; ++a) flyable += onSomePath(a) ? 1 : 0;
  for (std::size_t a = 0; a < n * n; ++a)
    if (onSomePath(a)) value[a] = 7.5 / static_cast<double>(flyable);
  const std::vector<char> in_lp(in.n * in.n, 1);
  const std::vector<RoundedCapacityCut> cuts = separateRoundedCapacity(
      in.n, value, in_lp, in.cost, in.shortest, in.start, in.end, in.capacity, 1e-4, 100);
  bool count = false;
  for (const RoundedCapacityCut& cut : cuts) {
    bool unit = true;
    for (const auto& term : cut.terms) unit = unit && term.second == 1.0;
    if (unit && cut.terms.size() == flyable) {
      EXPECT_EQ(cut.rhs, static_cast<double>(most));
      count = true;
    }
  }
  EXPECT_TRUE(count);
  SeededRandom rng(7);
  EXPECT_GT(checkCuts(in, rng, 8), 0u);
}

}  // namespace pdm
