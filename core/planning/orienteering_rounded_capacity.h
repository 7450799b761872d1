// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Rounded capacity cuts for the orienteering LP (planning/orienteering_lp.h): Chvatal-Gomory roundings of
// a resource's capacity row after a potential shift. For any potential phi with phi(j) - phi(i) <= c_ij
// (phi = d(start, .) or -d(., end), shortest-path distances), every path from the start to the end
// satisfies sum_a c'_a x_a = L - phi(end) + phi(start) <= C' with c'_a = c_a - phi(j) + phi(i) >= 0, so for
// any lambda > 0 and whole x, sum_a floor(lambda c'_a) x_a <= floor(lambda C'). The shift makes the arcs
// that head straight on free and charges the detours, whose count rounding then caps: a path cannot make
// 3.6 detours, and the LP's fractional mixtures of a path a little too long and one a little short are cut.
// Pure functions on plain vectors; thread-safe.
#include <cstddef>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

namespace pdm {

struct RoundedCapacityCut {
  std::vector<std::pair<std::size_t, double>> terms;  // (arc i * n + j, whole coefficient > 0)
  double rhs = 0.0;
};

// The walks' right-hand sides already computed, by (start, capacity, divisor): they depend on the LP's
// arcs and costs, not on its solution, so an LP keeps one per instance of its arcs (not thread-safe).
struct RoundedCapacityMemo {
  std::map<std::tuple<std::size_t, double, double>, double> walk_rhs;
};

// `arc_value`: x of the LP solution (n x n row-major); `in_lp`: the arcs the LP has (every other arc is on
// no path the caller cares about); `cost`, `shortest`: one resource's arc costs and their shortest-path
// closure (n x n); `capacity`: C with its rounding slack. At most `limit` cuts violated by more than
// `tolerance`, the most violated first, at most one per potential and lambda.
[[nodiscard]] std::vector<RoundedCapacityCut> separateRoundedCapacity(
    std::size_t n, const std::vector<double>& arc_value, const std::vector<char>& in_lp,
    const std::vector<double>& cost, const std::vector<double>& shortest, std::size_t start, std::size_t end,
    double capacity, double tolerance, std::size_t limit, RoundedCapacityMemo* memo = nullptr);

}  // namespace pdm
