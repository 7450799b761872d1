// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/backtracking_planner.h"

#include <algorithm>

#include "planning/search_context.h"

namespace pdm {
namespace {

class Search {
 public:
  Search(SearchContext& ctx, BacktrackingPlanner::Pruning pruning)
      : ctx_(ctx), pruning_(pruning), candidates_(ctx.problem().candidates) {}

  void run() {
    std::vector<int> path;
    visit(path, 0);
  }
  [[nodiscard]] long nodes() const { return nodes_; }

 private:
  // Returns false when the search must stop.
  bool visit(std::vector<int>& prefix, std::size_t top_branch) {
    if (prefix.size() > candidates_.size()) return true;
    if (pruning_ == BacktrackingPlanner::Pruning::OnPrefixFailure && !prefix.empty() &&
        !ctx_.evaluatePrefix(prefix).feasible)
      return true;
    // The node's call: prefix + home (and + each rally point, where the scenario has them).
    const Evaluation e = ctx_.evaluateCompletions(prefix);
    ++nodes_;
    const double fraction = prefix.empty() ? 0.0 : static_cast<double>(top_branch) / candidates_.size();
    ctx_.reportProgress(nodes_, fraction);
    if (ctx_.shouldStop()) return false;
    if (!e.feasible && pruning_ == BacktrackingPlanner::Pruning::OnCallFailure) return true;
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
      const int id = candidates_[i];
      if (std::find(prefix.begin(), prefix.end(), id) != prefix.end()) continue;
      prefix.push_back(id);
      const bool go_on = visit(prefix, prefix.size() == 1 ? i : top_branch);
      prefix.pop_back();
      if (!go_on) return false;
    }
    return true;
  }

  SearchContext& ctx_;
  BacktrackingPlanner::Pruning pruning_;
  const std::vector<int>& candidates_;
  long nodes_ = 0;
};

}  // namespace

PlanResult BacktrackingPlanner::solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                                      ProgressSink* progress) {
  // The paper mode keeps Algorithm 1's first-found rule; the exact variant breaks ties by the margin.
  const TieRule ties = pruning_ == Pruning::OnCallFailure ? TieRule::FirstFound : TieRule::Margin;
  SearchContext ctx(std::move(problem), stop, progress, name(), ties);
  Search search(ctx, pruning_);
  search.run();
  // Only the safe variant is exact whatever the simulator; the paper mode assumes monotone costs.
  return ctx.finish(pruning_ == Pruning::OnPrefixFailure, search.nodes());
}

PlannerInfo backtrackingPlannerInfo() {
  PlannerInfo info;
  info.name = "bt";
  info.title = "Backtracking (paper)";
  info.description =
      "The paper's Algorithm 1: depth-first over waypoint orders, one simulator call per node, backtracking "
      "when the prefix or its return home fails. Exact for simulators without cooling detours.";
  info.exact = false;
  info.make = [](const PlannerParams&) {
    return std::make_unique<BacktrackingPlanner>(BacktrackingPlanner::Pruning::OnCallFailure);
  };
  return info;
}

PlannerInfo safeBacktrackingPlannerInfo() {
  PlannerInfo info;
  info.name = "bt-safe";
  info.title = "Backtracking (exact)";
  info.description =
      "Backtracking that prunes only when the prefix itself fails, so a failing return leg never hides a "
      "better extension: the certified optimum for any simulator, at more calls than the paper mode.";
  info.exact = true;
  info.make = [](const PlannerParams&) {
    return std::make_unique<BacktrackingPlanner>(BacktrackingPlanner::Pruning::OnPrefixFailure);
  };
  return info;
}

}  // namespace pdm
