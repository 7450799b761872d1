// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/exact_planner.h"

#include <algorithm>
#include <numeric>

#include "planning/search_context.h"
#include "planning/unvisited_candidates.h"

namespace pdm {
namespace {

class Search {
 public:
  Search(SearchContext& ctx, bool use_bounds)
      : ctx_(ctx),
        bounds_(use_bounds ? &ctx.bounds() : nullptr),
        candidates_(ctx.problem().candidates),
        home_(ctx.problem().home_id) {}

  void run() {
    std::vector<int> prefix;
    visit(prefix, ctx_.evaluatePrefix(prefix), 0);
  }
  [[nodiscard]] long nodes() const { return nodes_; }

 private:
  // Returns false when the search must stop.
  // `node`: the evaluation of `prefix` (feasible: at most `allowed` samples failed on it).
  bool visit(std::vector<int>& prefix, const Evaluation& node, std::size_t top_branch) {
    ++nodes_;
    const double fraction = prefix.empty() ? 0.0 : static_cast<double>(top_branch) / candidates_.size();
    ctx_.reportProgress(nodes_, fraction);
    if (ctx_.shouldStop()) return false;

    const std::vector<int> open = unvisitedCandidates(candidates_, prefix);
    RouteBounds::NodeBounds nb;
    if (bounds_) nb = bounds_->evaluate(node, open);

    // Every completion's margin is at most the node's (a running minimum): ties with a larger margin can
    // only come from nodes whose margin so far exceeds the best route's (planning/route_score.h). Failures
    // only grow along a path.
    const double margin_ub = node.margin_bound;
    const int failures_lb = node.failures;
    // Lazy return: the route 'prefix + home' earns the node's reward, so it matters only if it could win.
    if (ctx_.mayImprove(node.reward, margin_ub, failures_lb) && (!bounds_ || nb.home_reachable)) {
      std::vector<int> test = prefix;
      test.push_back(home_);
      ctx_.evaluate(test);
      if (ctx_.shouldStop()) return false;
    }
    if (bounds_ && !ctx_.mayImprove(nb.upper_bound, margin_ub, failures_lb)) return true;

    // Children most promising first, so that the incumbent rises early and cuts the rest.
    std::vector<std::size_t> order(open.size());
    std::iota(order.begin(), order.end(), 0);
    const auto& scenario = ctx_.problem().scenario;
    auto reward = [&](std::size_t i) { return scenario.findWaypoint(open[i])->reward; };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (bounds_ && nb.child_bound[a] != nb.child_bound[b]) return nb.child_bound[a] > nb.child_bound[b];
      return reward(a) > reward(b);
    });
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::size_t i = order[k];
      // Sorted by bound, one margin bound for all, and the best only improves: once one child cannot beat
      // it, none of the rest can.
      if (bounds_ && !ctx_.mayImprove(nb.child_bound[i], margin_ub, failures_lb)) break;
      prefix.push_back(open[i]);
      const Evaluation e = ctx_.evaluatePrefix(prefix);
      const std::size_t branch = prefix.size() == 1 ? k : top_branch;
      const bool go_on = e.feasible ? visit(prefix, e, branch) : !ctx_.shouldStop();
      prefix.pop_back();
      if (!go_on) return false;
    }
    return true;
  }

  SearchContext& ctx_;
  const SampledBounds* bounds_;
  const std::vector<int>& candidates_;
  int home_;
  long nodes_ = 0;
};

}  // namespace

PlanResult ExactPlanner::solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                               ProgressSink* progress) {
  SearchContext ctx(problem, stop, progress, name());
  Search search(ctx, bound_ == Bound::Full);
  search.run();
  return ctx.finish(true, search.nodes());
}

PlannerInfo exactPlannerInfo() {
  PlannerInfo info;
  info.name = "exact";
  info.title = "Branch and bound (exact)";
  info.description =
      "Depth-first branch and bound: one forward leg per child, the return home only when it would beat the "
      "best route so far, and admissible energy and motor-heat bounds that cut branches which cannot. The "
      "certified optimum when it completes, at a fraction of the legs of backtracking; anytime when stopped.";
  info.params = {
      choiceParam("bound", {"full", "none"},
                  "full: prune with the energy and thermal upper bounds; none: only failed legs and "
                  "lazy returns (for testing the bounds)")};
  info.exact = true;
  info.make = [](const PlannerParams& params) {
    return std::make_unique<ExactPlanner>(params.getChoice("bound") == "none" ? ExactPlanner::Bound::None
                                                                              : ExactPlanner::Bound::Full);
  };
  return info;
}

}  // namespace pdm
