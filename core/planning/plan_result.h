// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What a planner returns (docs/planning.md section 7): a status, the best route, ranked candidates with their
// predicted reward and costs, the counters of docs/planning.md section 2, and the anytime history. Plain data.
#include <string>
#include <string_view>
#include <vector>

#include "mission/route_evaluator.h"
#include "planning/route_score.h"
#include "sim/failure_reason.h"

namespace pdm {

enum class PlanStatus {
  Optimal,     // proven optimum
  Feasible,    // best route found, not proven optimal
  Infeasible,  // the search finished and no route gets home
  Stopped,     // a stop condition ended the search first (the best route so far, if any, is returned)
};

[[nodiscard]] constexpr std::string_view planStatusName(PlanStatus s) {
  switch (s) {
    case PlanStatus::Optimal: return "optimal";
    case PlanStatus::Feasible: return "feasible";
    case PlanStatus::Infeasible: return "infeasible";
    case PlanStatus::Stopped: return "stopped";
  }
  return "stopped";
}

struct Candidate {
  std::vector<int> route;          // ids after the fault, ending at home
  bool feasible = false;
  FailureReason failure = FailureReason::None;
  double failure_time_s = 0.0;
  double reward = 0.0;
  double energy_cost = 0.0;
  double health_cost = 0.0;
  double energy_index_end = 0.0;
  double health_index_end = 0.0;
  double max_motor_temp_c = 0.0;
  double duration_s = 0.0;          // mission time at the end (landing or failure)
  double margin = 0.0;              // min over the flight after the fault of min(h_e, h_h)
  int samples = 1;                  // planning samples it was evaluated on (1: deterministic)
  int failures = 0;                 // of them, the failed ones
};

struct AnytimePoint {
  long calls = 0;
  long legs = 0;
  double elapsed_s = 0.0;
  double best_reward = 0.0;
};

struct PlanResult {
  std::string planner;
  PlanStatus status = PlanStatus::Infeasible;
  bool has_solution = false;
  std::vector<int> best_route;      // ending at home; empty without a solution
  double best_reward = 0.0;         // the whole mission's reward
  Candidate best;                   // details of best_route
  // How best_route won a tie of reward (planning/route_score.h): the paper's first-found rule (`bt`, `pf`)
  // or fewer failures, then the larger margin. `candidates` are always ranked by the margin rule.
  TieRule tie_rule = TieRule::Margin;
  std::vector<Candidate> candidates;   // distinct feasible routes, best first
  EvaluationCounters counters;
  long iterations = 0;
  double wall_s = 0.0;
  std::vector<AnytimePoint> history;   // one point per improvement of the best reward
};

}  // namespace pdm
