// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The linear-programming relaxation of the orienteering problem on a directed graph, after the branch and
// cut of Fischetti, Salazar-Gonzalez and Toth (1998): a path from a start node to an end node (a cycle when
// they coincide) through some of the other nodes, collecting the rewards of the nodes it visits, within the
// capacity of every resource whose cost per arc is given: lengths for the kinematic point, or lower bounds
// on each leg's energy and heat for the simulator (any arc costs that bound the true ones from below keep
// the relaxation a relaxation). Variables y_i (node i visited) and x_ij (arc i -> j flown) in [0, 1]; the
// degree equations; one row per resource; and the generalised subtour elimination constraints
// x(A(S)) <= y(S) - y_k (k in S), separated by maximum flow on the LP solution and kept in a pool for every
// later solve. solve() returns, for a start, the nodes still open and the capacities left, an upper bound on
// the reward every such path collects after its start, the same bound for each first arc (by its reduced
// cost) and each resource's dual price; all three from a dual solution checked by weak duality, so the
// solver's numerical error can only loosen them. A large LP prices its arcs
// (planning/orienteering_pricing.h): it starts with a few cheap arcs per node and adds those whose reduced
// cost could raise its value, while every bound it gives counts the arcs it has no column for as well, so it
// is admissible at every round. Its source orienteering_lp.cpp is the one file that includes COIN-OR CLP
// (orienteering_lp_bounds.cpp, the bounds, sees only multipliers). Not thread-safe: one LP, warm-started
// from solve to solve.
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace pdm {

class OrienteeringLp {
 public:
  struct Resource {
    std::vector<double> arc_cost;  // n x n row-major (from, to); +inf: the arc cannot be flown
  };

  struct Options {
    // Arc pricing from this many nodes on (docs/planning.md section 13: measured, it pays only on large
    // graphs); below it the LP has a column for every arc some path can fly from the start.
    std::size_t pricing_from_nodes = 90;
    std::size_t arcs_per_node = 8;   // priced: each node's cheapest outgoing and incoming arcs to start with
    std::vector<char> initial_arcs;  // priced: n x n, arcs to start with too (a known route's)
    // Per node, the place it stands for (empty: each node its own). The nodes of one place are copies of
    // it (one waypoint reached with different headings, docs/planning.md section 17): a path visits at most
    // one of them, a row sum y <= 1 per place of two or more nodes; and the shortest paths that covers and
    // rounded capacity cuts rest on are taken between places (a lower bound on those between the copies).
    std::vector<std::size_t> place;
  };
  // `rewards`: per node (n of them); every path ends at `end`.
  OrienteeringLp(std::vector<double> rewards, std::vector<Resource> resources, std::size_t end,
                 Options options);
  OrienteeringLp(std::vector<double> rewards, std::vector<Resource> resources, std::size_t end)
      : OrienteeringLp(std::move(rewards), std::move(resources), end, Options()) {}
  ~OrienteeringLp();
  OrienteeringLp(const OrienteeringLp&) = delete;
  OrienteeringLp& operator=(const OrienteeringLp&) = delete;

  // The statuses of the LP's columns and rows after a solve() (its last round's basis), for a later query
  // to start from: a branch's children from their parent's. Opaque; tied to the LP that took it.
  struct Basis;
  struct Query {
    std::size_t start = 0;
    std::vector<char> open;    // per node: may be visited (start and end are on every path anyway)
    std::vector<char> forced;  // per node (empty: none): must be visited (a branch of a search)
    std::vector<std::pair<std::size_t, std::size_t>> arcs_off, arcs_on;  // arcs fixed to 0 / to 1
    std::vector<double> capacity;  // per resource: what the path may spend
    bool count_end = true;         // the end's reward is collected by the path (not yet by its prefix)
    // Bounds below the cutoff may be reported as any value below it (the cut loop stops there).
    double cutoff = -std::numeric_limits<double>::infinity();
    int max_rounds = 40;  // separation rounds at most
    // The cut loop also stops when three rounds lowered the bound by less than this share of it.
    double tailing = 1e-4;
    // Asked after each round: true ends the loop with the bound reached so far (valid, only weaker).
    std::function<bool()> stop_requested;
    // Where the first solve starts (null, or another LP's: from the last solve's basis). Speed only: every
    // bound is checked by weak duality whatever the basis.
    std::shared_ptr<const Basis> warm_start;
  };
  struct Result {
    bool solved = false;   // false: the solver gave no answer (the bounds are +inf)
    bool feasible = true;  // false: no path from start to end fits the capacities
    // >= the reward collected after the start (start excluded, end included when count_end) by every path
    // that fits.
    double bound = std::numeric_limits<double>::infinity();
    // Per node j: the same for the paths whose first arc is start -> j (-inf: no such path).
    std::vector<double> first_arc;
    // Per resource, >= 0: a path that fits and spends s_r of resource r collects at most
    // bound - sum_r price_r (capacity_r - s_r).
    std::vector<double> capacity_price;
    // Reduced-cost fixing: per node, the same bound for the paths that visit it, and per arc (n x n
    // row-major, the diagonal unused) for the paths that fly it; +inf where nothing is known (a node or an
    // arc the query already fixes). A search may close every node and arc whose bound cannot beat its best.
    // solve() only (quickBound() leaves them empty).
    std::vector<double> node_in, arc_in;
    // The same for the paths that skip node i (+inf where the query fixes it): a search may force in every
    // node whose bound cannot beat its best.
    std::vector<double> node_out;
    int rounds = 0;       // LP solves
    int cuts_added = 0;   // to the pool by this query
    int arcs_priced = 0;  // columns added by pricing in this query
    // The cut loop ended because no cut was violated and no absent arc could raise the value: the bound is
    // the relaxation's optimum (false: stopped by its round limit, tailing off, the cutoff or a stop).
    bool converged = false;
    // The LP solution (solve() only): y per node, and whether it is a path (y and x whole, every cut held);
    // else a node or an arc to branch on (y fractional: `branch_node` < n; else the arc).
    std::vector<double> y;
    bool integral = false;
    std::size_t branch_node = static_cast<std::size_t>(-1);
    std::pair<std::size_t, std::size_t> branch_arc{0, 0};
  };
  // Re-optimises the LP for the query (warm-started), separating cuts, and keeps its dual multipliers.
  Result solve(const Query& query);
  // The bounds of the query from the multipliers of the last solve() alone (no simplex: one pass over the
  // rows and the open part of the graph); weaker than solve() but valid all the same. Unsolved before the
  // first solve().
  [[nodiscard]] Result quickBound(const Query& query) const;

  // A copy of this LP without the arcs `drop` marks (n x n row-major), holding this LP's cut pool (every cut
  // stays valid: an arc left out is an arc fixed to 0). For a search that has proven no path it still cares
  // about flies those arcs (reduced-cost fixing): a smaller LP makes every later solve cheaper.
  [[nodiscard]] std::unique_ptr<OrienteeringLp> without(const std::vector<char>& drop) const;

  [[nodiscard]] std::size_t end() const;
  [[nodiscard]] std::size_t columns() const;  // y and the arcs the LP has
  [[nodiscard]] bool priced() const;          // whether it prices its arcs (Options::pricing_from_nodes)
  [[nodiscard]] std::size_t poolSize() const;
  [[nodiscard]] std::shared_ptr<const Basis> basis() const;  // the current one

 private:
  struct Multipliers {  // one per row of the LP when they were taken, and the columns' reduced costs
    std::vector<double> pi, d;
    std::vector<double> arc_d;  // n x n: every flyable arc's reduced cost, whether it has a column or not
  };
  struct Cut;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pdm
