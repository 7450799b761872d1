// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Admissible upper bounds on the reward a search node can still reach (docs/planning.md section 5): the
// node's reward plus a fractional knapsack over the unvisited waypoints, whose weights are lower bounds on
// the energy and thermal weight of the leg into (or out of) each one, against the battery's energy budget and
// the motor's thermal capacity; plus energy reachability closed under shortest paths. Static leg bounds are
// tabulated once. Optionally (Options::completion_table, for long routes such as planning before take-off)
// also the completion table of planning/sector_completion_table.h, whose bound knows the order-dependent
// turns and helix circles and leaves out whole waypoints, with a margin bound that cuts ties (the smaller
// of both bounds is taken). Routes may end at any of the problem's terminals (home or a rally point): every
// leg "home" of the relaxation is the cheapest leg to any terminal, which keeps it admissible; the
// completion table assumes home is the only end and is built only then, and only without a geofence (its
// heading geometry is the direct legs', which detours change). Shares the problem (shared_ptr<const>);
// immutable after construction, thread-safe.
#include <limits>
#include <memory>
#include <vector>

#include "mission/node_bounds.h"
#include "mission/replanning_problem.h"
#include "planning/battery_energy_budget.h"
#include "planning/leg_cost_bound.h"
#include "planning/sector_completion_table.h"

namespace pdm {

class HeadingLegBound;
class SubsetCompletionBound;

class RouteBounds : public NodeBoundSource {
 public:
  struct Options {
    // Build the completion table when the problem allows it: no fault still to come (the table's leg
    // geometry assumes the present drive) and the table within table.max_bytes.
    bool completion_table = false;
    SectorCompletionTable::Options table;
    int threads = 1;  // to build the table with (the bounds do not depend on it)
    // First legs bounded from the state's point (BoundOptions::point_first_legs), not from its plan.
    bool point_first_legs = false;
  };

  explicit RouteBounds(std::shared_ptr<const ReplanningProblem> problem)
      : RouteBounds(std::move(problem), Options()) {}
  RouteBounds(std::shared_ptr<const ReplanningProblem> problem, const Options& options);
  ~RouteBounds() override;
  // Whether the completion table was built (Options::completion_table and the problem allowed it).
  [[nodiscard]] bool hasCompletionTable() const { return table_ != nullptr; }

  using NodeBounds = pdm::NodeBounds;  // mission/node_bounds.h
  // `unvisited`: candidate ids not yet reached (home excluded) from the node's end state `state`.
  [[nodiscard]] NodeBounds evaluate(const VehicleState& state, const std::vector<int>& unvisited) const {
    return evaluate(state, unvisited, -std::numeric_limits<double>::infinity());
  }
  // The same, for a search that only needs to know which bounds reach `cutoff` (its best reward): a bound
  // below it may be reported as any value below it, which saves the completion table most of its work.
  [[nodiscard]] NodeBounds evaluate(const VehicleState& state, const std::vector<int>& unvisited,
                                    double cutoff) const override;

  // The pieces, for tests: budgets at a state, and the leg bounds the relaxation uses.
  [[nodiscard]] double energyBudget(const VehicleState& s) const {
    return battery_.energyAbove(s.battery.q_b);
  }
  [[nodiscard]] double heatBudget(const VehicleState& s) const { return legs_.heatCapacity(s); }
  [[nodiscard]] LegCost firstLeg(const VehicleState& s, int to_id) const;
  // The first leg's bound as evaluate() takes it (from the plan, or from the point: Options).
  [[nodiscard]] LegCost firstLegFrom(const VehicleState& s, const Waypoint& to, double v_max) const;
  // Static leg between waypoints, with the heat bound of the voltage band that covers state `s`.
  [[nodiscard]] LegCost staticLeg(int from_id, int to_id, const VehicleState& s) const;

 private:
  struct Weights;  // per-node in/out weights (route_bounds.cpp)
  [[nodiscard]] int indexOf(int id) const;
  [[nodiscard]] std::size_t bandFor(double max_voltage_v) const;
  [[nodiscard]] double relaxation(const Weights& w, int skip, double energy_cap, double heat_cap,
                                  bool use_heat) const;
  // The least of `table` (n x n) from index a to any terminal.
  [[nodiscard]] double toTerminal(const std::vector<double>& table, std::size_t a) const;

  std::shared_ptr<const ReplanningProblem> problem_;
  BatteryEnergyBudget battery_;
  LegCostBound legs_;
  std::size_t n_ = 0;                   // places, indexed as in problem.places (waypoints, then rally points)
  int home_ = 0;                        // index of home
  std::vector<std::size_t> terminals_;  // indices of the problem's terminals, home first
  std::vector<double> reward_;
  std::vector<double> band_voltage_;       // descending upper bounds on the terminal voltage
  std::vector<double> energy_;             // n x n: static leg energy bounds (J)
  std::vector<std::vector<double>> heat_;  // per band, n x n: static leg heat bounds (J)
  std::vector<bool> heat_bounded_;         // per band: every static heat bound finite
  std::vector<double> shortest_;           // n x n: energy bounds closed under shortest paths
  // A sample with process noise can gain charge or lose heat at random: no energy or heat budget bounds it,
  // so only the rewards left do.
  bool noise_ = false;
  // The completion table and what it needs (null without it).
  std::unique_ptr<HeadingLegBound> heading_;
  std::unique_ptr<SectorCompletionTable> table_;
  std::unique_ptr<SubsetCompletionBound> subset_;
  std::vector<int> candidate_position_;  // per waypoint index: position in problem.candidates, or -1
  bool whole_rewards_ = true;            // every reward a whole number: a bound may be rounded down
  bool point_first_legs_ = false;        // Options::point_first_legs
  void tableBounds(const VehicleState& s, const Weights& w, double energy_cap, double cutoff,
                   NodeBounds& out) const;
  // evaluate()'s steps. With process noise only the rewards left bound a node.
  [[nodiscard]] NodeBounds rewardOnlyBounds(const VehicleState& s, const std::vector<int>& unvisited) const;
  // The first legs from the node's state to each unvisited waypoint and to each terminal (`e1_end`,
  // `h1_end`); `use_heat` turns false where a flyable first leg has no finite heat bound.
  void firstLegWeights(const VehicleState& s, double v_max, Weights& w, std::vector<double>& e1_end,
                       std::vector<double>& h1_end, bool& use_heat) const;
  // The static legs in and out of each unvisited waypoint (among the unvisited and to the terminals).
  void staticLegWeights(const std::vector<double>& heat, Weights& w) const;
  // Which unvisited waypoints the energy left can reach and still get home (shortest-path closed).
  void markReachable(double energy_cap, Weights& w) const;
};

}  // namespace pdm
