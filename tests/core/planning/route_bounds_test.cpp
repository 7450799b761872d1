// SPDX-License-Identifier: GPL-3.0-or-later
// Property tests of the bounds behind the exact planner: every bound is checked against the simulated
// value it bounds, on random small scenarios (tests/core/planning/small_problems.h) and on paper-07.
#include "planning/route_bounds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>

#include "brute_force.h"
#include "planning/battery_energy_budget.h"
#include "planning/fractional_knapsack.h"
#include "planning/leg_cost_bound.h"
#include "sim/battery_discharge.h"
#include "small_problems.h"

namespace pdm {
namespace {

// Every leg flown from a prefix whose forward legs succeed: f(prefix, start of the leg, target id, outcome).
using LegVisitor = std::function<void(const std::vector<int>&, const VehicleState&, int, const Evaluation&)>;
void forEachLeg(const std::shared_ptr<const ReplanningProblem>& problem, const LegVisitor& f) {
  RouteEvaluator ev(problem);
  std::vector<int> prefix;
  std::function<void(const VehicleState&)> walk = [&](const VehicleState& state) {
    std::vector<int> targets = problem->candidates;
    targets.push_back(problem->home_id);
    for (int id : targets) {
      if (std::find(prefix.begin(), prefix.end(), id) != prefix.end()) continue;
      prefix.push_back(id);
      const Evaluation e = id == problem->home_id ? ev.evaluate(prefix) : ev.evaluatePrefix(prefix);
      prefix.pop_back();
      f(prefix, state, id, e);
      if (id == problem->home_id || !e.feasible) continue;
      prefix.push_back(id);
      walk(*e.end);
      prefix.pop_back();
    }
  };
  walk(problem->start);
}

// The small problems, and one of them in two steady winds (the certificate's bounds hold in those too).
std::vector<test::NamedProblem> smallProblemsAndSteadyWinds() {
  std::vector<test::NamedProblem> problems = test::smallProblems();
  for (const double wind : {4.0, 9.0}) {
    Scenario s = test::randomScenario(7, 2);
    s.environment = Environment{WindForecast{wind, 250.0}, std::nullopt};
    problems.push_back(
        {"random 7 wp seed 2, steady wind " + std::to_string(wind), buildReplanningProblem(s)});
  }
  return problems;
}

}  // namespace

TEST(BoundsFractionalKnapsack, TakesTheBestRatiosFirstAndAFractionOfTheNext) {
  std::vector<KnapsackItem> items{{10, 5}, {30, 10}, {12, 3}, {5, 10}};
  // Ratios 4 (12/3), 3 (30/10), 2 (10/5), 0.5: capacity 15 takes 12 + 30 and 2/5 of the 10.
  EXPECT_DOUBLE_EQ(fractionalKnapsack(items, 15.0), 12.0 + 30.0 + 4.0);
}

TEST(BoundsFractionalKnapsack, NonPositiveWeightsAreFreeAndWidenTheCapacity) {
  std::vector<KnapsackItem> items{{7, -4}, {20, 8}, {3, 0}};
  // The cooling item is taken and its 4 is added back: 4 + 4 = 8 fits the 20 entirely.
  EXPECT_DOUBLE_EQ(fractionalKnapsack(items, 4.0), 7.0 + 20.0 + 3.0);
  std::vector<KnapsackItem> tight{{7, -1}, {20, 8}};
  EXPECT_DOUBLE_EQ(fractionalKnapsack(tight, 1.0), 7.0 + 20.0 * 2.0 / 8.0);
  // A heat margin below zero can still be met when a cooling leg is flown: not infeasible.
  std::vector<KnapsackItem> rescued{{7, -3}, {20, 8}};
  EXPECT_DOUBLE_EQ(fractionalKnapsack(rescued, -2.0), 7.0 + 20.0 / 8.0);
}

TEST(BoundsFractionalKnapsack, NoSubsetFitsANegativeCapacity) {
  std::vector<KnapsackItem> items{{7, -1}, {20, 8}};
  EXPECT_EQ(fractionalKnapsack(items, -2.0), -std::numeric_limits<double>::infinity());
}

TEST(BoundsBatteryEnergy, BoundsTheEnergyOfAWholeDischargeAndIsNotVacuous) {
  const auto problem = buildReplanningProblem(test::randomScenario(5, 1));
  const BatteryModel& battery = problem->model->battery();
  const BatteryState full = battery.initialState(1.0);
  const BatteryEnergyBudget budget(battery, full.q_b);
  EXPECT_DOUBLE_EQ(budget.energyAbove(budget.floorCharge()), 0.0);
  EXPECT_GT(budget.energyAbove(full.q_b), budget.energyAbove(0.5 * (full.q_b + budget.floorCharge())));
  for (double current : {10.0, 35.0, 80.0}) {
    DischargeOptions o;
    o.current_a = current;
    o.dt_s = 1.0;
    const DischargeResult d = simulateConstantCurrentDischarge(battery.params(), o);
    ASSERT_TRUE(d.reached_eod);
    double delivered = 0.0;
    double max_voltage = 0.0;
    for (std::size_t i = 1; i < d.samples.size(); ++i) {
      const auto& a = d.samples[i - 1];
      const auto& b = d.samples[i];
      delivered += 0.5 * (a.voltage_v + b.voltage_v) * current * (b.t_s - a.t_s);
      max_voltage = std::max({max_voltage, a.voltage_v, b.voltage_v});
    }
    EXPECT_LE(delivered, budget.energyAbove(full.q_b)) << current << " A";
    EXPECT_LE(max_voltage, budget.maxVoltage(full.q_b)) << current << " A";
    // The pack's internal losses are a few per cent at these currents: the budget is a useful bound.
    if (current <= 35.0) {
      EXPECT_GE(delivered, 0.9 * budget.energyAbove(full.q_b)) << current << " A";
    }
  }
}

TEST(BoundsLegCost, DragBoundIsBelowTheDragOfEveryConditionItCovers) {
  const auto problem = buildReplanningProblem(test::randomScenario(5, 2));
  const LegCostBound legs(*problem);
  const VehicleModel& model = *problem->model;
  const double home = problem->sim_options.home_alt_amsl_m;
  const double gamma_cap = (model.params().gamma_max_deg + 5.0) * std::numbers::pi / 180.0;
  const double bank_max = 30.0 * std::numbers::pi / 180.0;
  const double bound = legs.dragLowerBound(25.0, 45.0, 300.0, 900.0, bank_max, gamma_cap);
  EXPECT_GT(bound, 0.0);
  double least = INFINITY;
  for (double v = 25.0; v <= 45.0; v += 1.0)
    for (double z = 300.0; z <= 900.0; z += 150.0)
      for (double bank = 0.0; bank <= bank_max + 1e-12; bank += bank_max / 4)
        for (double g = -gamma_cap; g <= gamma_cap + 1e-12; g += gamma_cap / 4) {
          const double drag = model.aero().forces(FlightCondition{v, g, bank, home + z}).drag_n;
          EXPECT_LE(bound, drag) << v << " m/s, z " << z << ", bank " << bank << ", gamma " << g;
          least = std::min(least, drag);
        }
  EXPECT_GE(bound, 0.8 * least);  // and not vacuous
}

TEST(BoundsRoute, LegBoundsAreBelowTheEnergyAndHeatTheSimulatorSpends) {
  long legs = 0, heat_legs = 0, static_legs = 0, static_heat_legs = 0;
  for (const auto& [label, problem] : test::smallProblems()) {
    SCOPED_TRACE(label);
    const RouteBounds bounds(problem);
    double tightest = INFINITY;  // first-leg energy bound / energy budget spent, over the problem's legs
    const LegVisitor check = [&](const std::vector<int>& prefix, const VehicleState& from, int id,
                                 const Evaluation& e) {
      if (!e.feasible) return;  // a failed leg stops anywhere; the search never relies on its bound then
      ++legs;
      const double spent_energy = bounds.energyBudget(from) - bounds.energyBudget(*e.end);
      const double spent_heat = bounds.heatBudget(from) - bounds.heatBudget(*e.end);
      const LegCost first = bounds.firstLeg(from, id);
      ASSERT_TRUE(first.flyable);
      EXPECT_LE(first.energy_j, spent_energy) << "leg to " << id << " after " << prefix.size();
      if (spent_energy > 0) tightest = std::min(tightest, first.energy_j / spent_energy);
      if (std::isfinite(first.heat_j)) {
        ++heat_legs;
        EXPECT_LE(first.heat_j, spent_heat) << "leg to " << id << " after " << prefix.size();
      }
      if (prefix.empty()) return;  // the root is where the fault struck, not at a waypoint
      ++static_legs;
      const LegCost between = bounds.staticLeg(prefix.back(), id, from);
      EXPECT_LE(between.energy_j, spent_energy) << prefix.back() << " -> " << id;
      EXPECT_LE(between.heat_j, spent_heat) << prefix.back() << " -> " << id;
      if (std::isfinite(between.heat_j)) ++static_heat_legs;
    };
    forEachLeg(problem, check);
    // The first leg replicates the simulator's own segments: its bound is nearly the whole budget spent
    // (the rest is the pack's internal loss and the bounded speed changes). Not so while the fault is
    // still to come: the bound then assumes the healthy drive for the whole leg (still admissible above).
    if (std::isfinite(tightest) && problem->fault_occurred) {
      EXPECT_GT(tightest, 0.9);
    }
  }
  EXPECT_GT(legs, 100);
  EXPECT_GT(heat_legs, 50);  // the faulted motor's heat is bounded
  EXPECT_GT(static_legs, 50);
  EXPECT_GT(static_heat_legs, 50);
}

// The certificate's bound (LegCostBound::Options::spread_climb) counts the induced drag a leg's climb cannot
// spare. It must stay below every leg the simulator flies from a waypoint, in calm air and in a steady wind,
// and be tighter than the heuristics' bound on most legs (it is never looser).
TEST(BoundsLegCost, TheSpreadClimbBoundIsBelowEveryLegFlownAndTighterThanTheLooseOne) {
  const std::vector<test::NamedProblem> problems = smallProblemsAndSteadyWinds();
  long legs = 0, tighter = 0;
  for (const auto& [label, problem] : problems) {
    SCOPED_TRACE(label);
    const RouteBounds bounds(problem);  // its energy budget: what a leg spends
    const LegCostBound loose(*problem);
    LegCostBound::Options spread;
    spread.spread_climb = true;
    const LegCostBound tight(*problem, spread);
    const BatteryEnergyBudget battery(problem->model->battery(), problem->start.battery.q_b);
    const double v = battery.maxVoltage(problem->start.battery.q_b);
    forEachLeg(problem,
               [&](const std::vector<int>& prefix, const VehicleState& from, int id, const Evaluation& e) {
                 if (!e.feasible || prefix.empty()) return;  // from a waypoint, as the certificate's arcs
                 const double spent = bounds.energyBudget(from) - bounds.energyBudget(*e.end);
                 const Waypoint& a = problem->waypoint(prefix.back());
                 const Waypoint& b = problem->waypoint(id);
                 const double lo = loose.cost(loose.profileBetween(a, b), v).energy_j;
                 const double hi = tight.cost(tight.profileBetween(a, b), v).energy_j;
                 ++legs;
                 EXPECT_LE(hi, spent) << prefix.back() << " -> " << id;
                 EXPECT_GE(hi, lo) << prefix.back() << " -> " << id;
                 if (hi > lo * (1.0 + 1e-3)) ++tighter;
               });
  }
  EXPECT_GT(legs, 100);
  EXPECT_GT(2 * tighter, legs);  // level and gently climbing legs: most of them
}

// With the pack's own losses counted (LegCostBound::Options::pack_losses) a leg's bound is a share of what
// the bulk charge gives, and only a whole route's sum is bounded: by the bulk energy it spends plus the
// allowance. Checked on every route that lands on the small missions, in calm air and in a steady wind.
TEST(BoundsLegCost, WithThePacksLossesEveryRouteStillSpendsMoreThanItsBoundsSum) {
  const std::vector<test::NamedProblem> problems = smallProblemsAndSteadyWinds();
  long routes = 0, counted = 0, gained = 0;
  double least_slack = INFINITY;  // (bulk spent + allowance - sum of bounds) / bulk spent, over the routes
  for (const auto& [label, problem] : problems) {
    SCOPED_TRACE(label);
    LegCostBound::Options spread;
    spread.spread_climb = true;
    const LegCostBound without(*problem, spread);
    const LegCostBound with(*problem, LegCostBound::tightest());
    if (with.countsPackLosses()) ++counted;
    const BatteryEnergyBudget battery(problem->model->battery(), problem->start.battery.q_b);
    const double v = battery.maxVoltage(problem->start.battery.q_b);
    const double allowance = with.packLossAllowance(problem->start);
    forEachLeg(problem, [&](const std::vector<int>& prefix, const VehicleState&, int id,
                            const Evaluation& e) {
      if (id != problem->home_id || !e.feasible || !e.end) return;
      std::vector<int> route = prefix;
      route.push_back(id);
      const auto sum = [&](const LegCostBound& legs) {
        double total = legs.fromState(problem->start, problem->waypoint(route.front()), v).energy_j;
        for (std::size_t k = 1; k < route.size(); ++k)
          total +=
              legs.cost(legs.profileBetween(problem->waypoint(route[k - 1]), problem->waypoint(route[k])), v)
                  .energy_j;
        return total;
      };
      const double spent =
          battery.energyAbove(problem->start.battery.q_b) - battery.energyAbove(e.end->battery.q_b);
      const double bounded = sum(with);
      ++routes;
      EXPECT_LE(bounded, spent + allowance) << routes;
      least_slack = std::min(least_slack, (spent + allowance - bounded) / spent);
      if (bounded - allowance > sum(without)) ++gained;
    });
  }
  std::cout << "[ figures  ] pack losses counted on " << counted << " of " << problems.size() << " problems; "
            << gained << " of " << routes << " routes bounded tighter; least slack " << least_slack << "\n";
  EXPECT_GE(counted, static_cast<long>(problems.size()) - 1);
  EXPECT_GT(routes, 50);
  EXPECT_GT(2 * gained, routes);
}

TEST(BoundsRoute, NodeAndChildBoundsAreAboveTheBestCompletionFoundByBruteForce) {
  long nodes = 0, cut = 0, children_cut = 0, homes_cut = 0;
  for (const auto& [label, problem] : test::smallProblems()) {
    SCOPED_TRACE(label);
    const RouteBounds bounds(problem);
    const test::BruteForceResult brute = test::bruteForce(problem);
    RouteEvaluator ev(problem);
    for (const auto& [prefix, best] : brute.best_from) {
      const Evaluation e = ev.evaluatePrefix(prefix);
      if (!e.feasible) continue;
      ++nodes;
      const std::vector<int> open = test::unvisitedAfter(*problem, prefix);
      const RouteBounds::NodeBounds nb = bounds.evaluate(*e.end, open);
      EXPECT_GE(nb.upper_bound, best) << "prefix of " << prefix.size();
      if (nb.upper_bound < brute.best_reward) ++cut;
      for (std::size_t i = 0; i < open.size(); ++i) {
        std::vector<int> child = prefix;
        child.push_back(open[i]);
        EXPECT_GE(nb.child_bound[i], brute.best_from.at(child)) << "child " << open[i];
        if (nb.child_bound[i] < brute.best_reward) ++children_cut;
      }
      if (!nb.home_reachable) {
        ++homes_cut;
        std::vector<int> route = prefix;
        route.push_back(problem->home_id);
        EXPECT_FALSE(ev.evaluate(route).feasible);
      }
    }
  }
  EXPECT_GT(nodes, 100);
  // Not vacuous: the bounds cut nodes, children before their leg is flown, and hopeless returns.
  EXPECT_GT(cut, 10);
  EXPECT_GT(children_cut, 100);
  EXPECT_GT(homes_cut, 0);
}

}  // namespace pdm
