// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The inside of planning/orienteering_lp.h, shared by its two sources: orienteering_lp.cpp (the LP itself,
// the one file that calls COIN-OR CLP) and orienteering_lp_bounds.cpp (the weak-duality bounds from a set
// of multipliers, over every arc, with a column or not; no CLP). Not part of the library's interface.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <vector>

#include "planning/orienteering_cuts.h"
#include "planning/orienteering_lp.h"
#include "planning/orienteering_rounded_capacity.h"

class ClpSimplex;

namespace pdm {
namespace orienteering_lp_detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Room for rounding on a capacity: a path that fits must never be cut off.
inline double withSlack(double cap) {
  return cap + 1e-9 * std::max(1.0, std::abs(cap)) + 1e-9;
}

}  // namespace orienteering_lp_detail

// A row of the pool. Inner: the subtour elimination constraint x(A(S)) - y(S \ {k}) <= 0 (valid for every
// path with distinct ends, and for a cycle whose node is outside S). Into: the same as x(delta^-(S)) - y_k
// >= 0 (fewer coefficients when S is large; valid while the start is outside S). Cover: sum_S y <= |S| - 1,
// valid while no path from the query's start to the end through S fits a capacity. Rounded: a rounded
// capacity cut (planning/orienteering_rounded_capacity.h), valid for the paths from its start within its
// capacity of its resource. Place: sum_S y <= 1 over the copies S of one place (Options::place), valid for
// every path; made with the LP, never purged.
struct OrienteeringLp::Cut {
  enum Kind { Inner, Into, Cover, Rounded, Place } kind = Inner;
  std::vector<char> member;        // S, per node (Rounded: none)
  std::vector<std::size_t> nodes;  // Cover, Place: S as a list
  std::size_t k = 0;               // Inner, Into: the node of S the cut is written for
  RoundedCapacityCut rounded;      // Rounded: its arcs' coefficients and right-hand side
  std::size_t start = 0;           // Rounded: the start, the resource and the capacity it holds for
  std::size_t resource = 0;
  double capacity = 0.0;
  long id = 0;  // unique in its LP: a basis names its rows by it (purges renumber the rows)
  // Cover: per resource, the least a path from `least_from` through S costs (valid() asks it of every query
  // and every round's bound; a search keeps its start).
  mutable std::size_t least_from = static_cast<std::size_t>(-1);
  mutable std::vector<double> least;
};

// Statuses as CLP keeps them (one byte per column, then per row): the columns' by index (they are never
// deleted), the rows before the pool by index, the pool's by cut id (a row added since starts basic, a row
// purged since is gone; CLP's factorisation mends the count of basic variables).
struct OrienteeringLp::Basis {
  const void* owner = nullptr;
  std::vector<unsigned char> columns, fixed_rows;
  std::vector<std::pair<long, unsigned char>> cut_rows;  // sorted by id
};

struct OrienteeringLp::Impl {
  std::size_t n = 0;
  std::size_t end = 0;
  std::vector<double> reward;
  std::vector<Resource> resources;
  std::vector<std::vector<double>> shortest;  // per resource, arc costs closed under shortest paths
  std::vector<double> objective;              // per column
  std::vector<int> column;                    // per arc (n x n): its column, -1 when the LP has none
  // Per arc: some path may fly it (finite costs, not left out): the full LP's columns. Priced, some have
  // no column yet; every bound counts them all.
  std::vector<char> candidate;
  Options options;
  bool pricing = false;
  std::vector<Cut> cuts;  // row 2n + R + c
  long next_cut_id = 0;
  std::set<std::vector<std::size_t>> cover_sets;
  std::vector<RoundedCapacityMemo> rounded_memo;  // per resource
  std::unique_ptr<ClpSimplex> lp;  // made by OrienteeringLp's constructor (orienteering_lp.cpp)
  Multipliers last;                // of the last solve
  std::vector<int> fixed_arcs;     // arc columns whose bounds the last query changed
  // Rows separated in one round, added to the LP at once (CLP rebuilds its row copy on every addition).
  struct PendingRows {
    std::vector<double> lo, hi;
    std::vector<int> starts{0};  // CoinBigIndex (int: checked in orienteering_lp.cpp)
    std::vector<int> index;
    std::vector<double> value;
  } pending;

  [[nodiscard]] int y(std::size_t i) const { return static_cast<int>(i); }
  [[nodiscard]] bool placed() const { return !options.place.empty(); }
  [[nodiscard]] std::size_t placeOf(std::size_t i) const {
    return i < options.place.size() ? options.place[i] : i;
  }
  // With copies: the subtour cuts of the places' graph (the LP solution summed over each place's copies),
  // each lifted to the copies of its places; how many.
  std::size_t separatePlaceSubtours(const Query& q, const std::vector<double>& arc_value,
                                    const std::vector<double>& yv, const std::vector<char>& alive);
  // The column of arc i -> j; -1 when the LP has none (an arc no path may fly: infinite cost, or left out).
  [[nodiscard]] int arc(std::size_t i, std::size_t j) const { return column[i * n + j]; }
  [[nodiscard]] int outRow(std::size_t i) const { return static_cast<int>(i); }
  [[nodiscard]] int inRow(std::size_t i) const { return static_cast<int>(n + i); }
  [[nodiscard]] int resourceRow(std::size_t r) const { return static_cast<int>(2 * n + r); }
  [[nodiscard]] int cutRow(std::size_t c) const { return static_cast<int>(2 * n + resources.size() + c); }

  [[nodiscard]] bool forced(const Query& q, std::size_t i) const {
    return i == q.start || i == end || (i < q.forced.size() && q.forced[i]);
  }
  [[nodiscard]] bool open(const Query& q, std::size_t i) const {
    return forced(q, i) || (i < q.open.size() && q.open[i]);
  }
  // Whether a path of the query may fly arc i -> j: both ends open, a flyable arc, nothing entering the
  // start or leaving the end (of a path that is no cycle). Its fixing (arcs_off / arcs_on) aside.
  [[nodiscard]] bool onSomePath(const Query& q, std::size_t i, std::size_t j) const {
    const bool cycle = q.start == end;
    return i != j && open(q, i) && open(q, j) && (i != end || cycle) && (j != q.start || cycle) &&
           candidate[i * n + j];
  }
  [[nodiscard]] double capacity(const Query& q, std::size_t r) const {
    return r < q.capacity.size() ? q.capacity[r] : orienteering_lp_detail::kInf;
  }
  // Whether a cut holds for every path of the query.
  [[nodiscard]] bool valid(const Cut& cut, const Query& q) const;

  void build();
  // Columns for the arcs `arcs` (indices i * n + j), with their coefficients in every row of the pool.
  void addArcColumns(const std::vector<std::size_t>& arcs);
  // Per arc, how the query fixes it: -1 not (its box [0, 1]), 0 off, 1 on; empty when it fixes none.
  [[nodiscard]] std::vector<signed char> arcBoxes(const Query& q) const;
  // Per arc: absent from the LP yet flyable by a path of the query (open ends, not fixed off).
  [[nodiscard]] std::vector<char> absentForQuery(const Query& q) const;
  // Adds the absent arcs whose reduced cost under `m` is positive (at most a few per node); how many.
  std::size_t price(const Query& q, const Multipliers& m);
  // Priced: the query's arcs out of its start and those it fixes to 1, before its first solve; how many.
  std::size_t addQueryArcs(const Query& q);
  // Priced: every absent arc of the query (a restricted LP without a path); how many.
  std::size_t addEveryAbsentArc(const Query& q);
  void prepare(const Query& q);
  void restore(const Basis& b);  // a basis this LP took (another's is ignored)
  [[nodiscard]] Multipliers multipliers(double sign) const;
  [[nodiscard]] std::vector<double> absentArcReducedCosts(const Multipliers& m) const;
  [[nodiscard]] Result evaluate(const Query& q, const Multipliers& m) const;
  // The reduced-cost fixing bounds (Result::node_in, arc_in) of `out`, which evaluate(q, m) gave: solve()
  // only, once for the bound it returns, not in the cut loop or quickBound().
  void addFixingBounds(const Query& q, const Multipliers& m, Result& out) const;
  std::size_t separate(const Query& q);
  void addSubtourCut(const SubtourSet& s);
  void addCoverCut(std::vector<std::size_t> nodes);
  void addPlaceRows();  // one Place row per place of two or more nodes (Options::place)
  // Per resource, arc costs closed under shortest paths (between places when Options::place is given).
  void computeShortestPaths();
  void addRoundedCut(RoundedCapacityCut cut, std::size_t start, std::size_t resource, double capacity);
  // Unpriced LPs: the rounded capacity cuts of the last solution, for the query's capacities; how many.
  // (orienteering_lp_rows.cpp, with the add*Cut functions.) `arc_value`: x per arc, n x n.
  std::size_t separateRounded(const Query& q, const std::vector<double>& arc_value);
  void queueRow(const std::vector<int>& index, const std::vector<double>& value, double lo, double hi);
  void flushRows();
  void describeSolution(Result& r) const;
  // Drops the cuts slack in the last solution once the pool is past its cap; whether it dropped any (the
  // multipliers taken before then no longer match the rows).
  bool purge();
};

}  // namespace pdm
