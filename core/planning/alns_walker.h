// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One search trajectory of the `alns` planner (planning/alns_planner.h): adaptive large neighbourhood search
// on one route for the orienteering problem with the simulator as cost (docs/planning.md section 8). Each
// iteration removes waypoints (at random, the worst by reward per energy saved, a stretch of the route, or a
// waypoint with its nearest neighbours on the route — chosen by adaptive weights), re-inserts the best by
// reward per joule and reorders where that is cheaper, all priced with the kinematic energy model
// (planning/planned_route.h, the rung's fast model: mission/flight_model.h) against an energy capacity
// calibrated on the routes simulated so far (the
// spent-to-modelled ratio of the last feasible route, the budget at which a route last ran out), and then
// simulates the one route that results, dropping its last insertions if it does not get home. Acceptance is
// simulated annealing on reward with the margin as tie-break. Its random numbers are its own (seeded) and it
// only reads the shared evaluator, so what it does never depends on which thread runs it or when. Borrows
// everything it is given; one thread at a time.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mission/flight_model.h"
#include "mission/leg_cost_matrix.h"
#include "mission/seeded_random.h"
#include "planning/operator_weights.h"
#include "planning/planned_route.h"
#include "planning/search_context.h"
#include "sim/route_hash.h"

namespace pdm {

class AlnsWalker {
 public:
  struct Settings {
    double removal_share = 0.3;    // a destroy removes 1 .. this share of the route's waypoints
    double noise = 0.2;            // insertion scores are multiplied by a factor in [1 - noise, 1 + noise]
    int cooling_iterations = 300;  // one annealing cycle, after which the temperature is raised again
  };
  struct Found {             // a feasible simulated route
    std::vector<int> route;  // ending at home
    Evaluation evaluation;
  };

  // `energy` and `legs`: the fast model of the rung the context's evaluator flies (mission/flight_model.h).
  AlnsWalker(SearchContext& ctx, const LegEstimator& energy, const LegCostMatrix& legs,
             const StopCondition& stop, std::uint64_t seed, const Settings& settings);

  // Greedy insertion from the empty route, with the insertion noise scaled by `noise_scale`.
  void construct(double noise_scale);
  void iterate();
  // Forgets its route and its best and builds a new one as construct() does (what it has learnt of the
  // energy calibration, the operators and the simulated routes stays): a fresh start elsewhere.
  void restart(double noise_scale);
  // Continues from a route another walker found (feasible, ending at home).
  void adopt(const Found& found);
  // Descends by exchanges from `start` (planning/exchange_moves.h): one visited waypoint replaced by an
  // unvisited one worth more, the model's cheapest first, each simulated, until no exchange is better
  // (as the search context ranks routes). What destroy and repair miss near the capacity, where the model
  // rules out a route that flies. True when it found a better route, which then becomes its current and best
  // route (else they stay as they were).
  bool descend(const Found& start);

  [[nodiscard]] bool hasBest() const { return has_best_; }
  [[nodiscard]] const Found& best() const { return best_; }
  // The feasible routes simulated since the last call, in the order they were simulated.
  [[nodiscard]] std::vector<Found> takeFound();
  // True once the deadline or a stop request cut an iteration short.
  [[nodiscard]] bool stopped() const { return stopped_; }

 private:
  struct State {
    explicit State(LegMemo& legs, int home) : plan(legs, home) {}
    PlannedRoute plan;
    Evaluation eval;  // of plan.body() + home, once simulated
  };
  enum Destroy { kRandom, kWorst, kStretch, kRelated, kDestroyOps };

  // Simulates body + each terminal (home, rally points; memoised) and calibrates on them; the best
  // completion, its route in last_route_; nullptr when the search must stop.
  const Evaluation* simulate(const std::vector<int>& body, double model_j);
  // One route (memoised); nullptr when the search must stop.
  const Evaluation* simulateRoute(const std::vector<int>& route, double model_j);
  // Model joules a route may draw: the usable budget over the spent-to-modelled ratio.
  [[nodiscard]] double capacity() const { return usable_j_ / kappa_; }
  // Inserts by reward per joule while the capacity allows; returns the waypoints inserted, in order.
  std::vector<int> insertGreedily(PlannedRoute& plan, double noise);
  // Simulates the plan's route, dropping the last insertions until it gets home (or the tries run out).
  const Evaluation* settle(PlannedRoute& plan, std::vector<int>& inserted);
  std::vector<int> destroy(int op, const PlannedRoute& plan, double share);
  void kick();
  [[nodiscard]] std::vector<int> unvisited(const std::vector<int>& body) const;
  [[nodiscard]] double reward(int id) const;
  [[nodiscard]] double objective(const Evaluation& e) const { return e.reward + margin_weight_ * e.margin; }
  [[nodiscard]] double temperature() const;
  double jitter(double noise) { return 1.0 + noise * (2.0 * rng_.uniform01() - 1.0); }

  SearchContext& ctx_;
  const ReplanningProblem& problem_;
  LegMemo memo_legs_;  // before current_, which borrows it
  const LegCostMatrix& legs_;
  const FlightModel& model_;  // the rung: the budget a state has left
  StopCondition stop_;
  Settings settings_;
  SeededRandom rng_;
  double budget_j_ = 0.0;  // energy budget at the start
  // Of it, what a route can spend before the battery runs out: at least what a feasible route spent, at
  // most where one ran out (a prior below the whole budget until then).
  double usable_j_ = 0.0, feasible_spent_j_ = 0.0, failed_spent_j_ = 0.0;
  double kappa_ = 1.0;          // budget spent per model joule on the last feasible route
  double margin_weight_ = 0.0;  // reward one unit of margin is worth in the annealing objective
  double mean_reward_ = 1.0;
  std::vector<int> last_route_;  // the route of simulate()'s last answer
  State current_;
  bool has_current_ = false;
  Found best_;
  bool has_best_ = false;
  bool stopped_ = false;
  long iteration_ = 0;   // of the annealing cycle
  long since_best_ = 0;  // iterations since the best route improved
  using Weights = OperatorWeights<kDestroyOps>;
  Weights weights_;  // of the destroy operators
  std::unordered_map<std::vector<int>, Evaluation, RouteHash> memo_;
  std::vector<Found> found_;
};

}  // namespace pdm
