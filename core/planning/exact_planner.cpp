// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/exact_planner.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "parallel/worker_pool.h"
#include "planning/alns_planner.h"
#include "planning/sampled_bounds.h"
#include "planning/search_context.h"
#include "planning/unvisited_candidates.h"

namespace pdm {
namespace {

using Options = ExactPlanner::Options;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Rounds without a better route after which the warm start hands over to the proof.
constexpr long kWarmStartPatience = 25;

class Search {
 public:
  Search(SearchContext& ctx, std::shared_ptr<const ReplanningProblem> problem, const Options& options)
      : ctx_(ctx),
        problem_(std::move(problem)),
        options_(options),
        candidates_(ctx.problem().candidates),
        home_reward_(ctx.problem().waypoint(ctx.problem().home_id).reward) {
    if (options_.bound == ExactPlanner::Bound::None) return;
    // Before take-off the routes are long and energy binds: the table pays for itself at once. After a fault
    // routes are a few waypoints long and heat binds, where the knapsack's thermal bound does the work.
    const bool long_routes = !problem_->fault_occurred;
    RouteBounds::Options b = boundOptions();
    b.completion_table = options_.table == ExactPlanner::Table::On ||
                         (options_.table == ExactPlanner::Table::Auto && long_routes);
    bounds_ = std::make_unique<SampledBounds>(problem_, b);
  }

  void run() {
    std::vector<int> prefix;
    visit(prefix, ctx_.evaluatePrefix(prefix), 0);
  }
  [[nodiscard]] long nodes() const { return nodes_; }

 private:
  [[nodiscard]] RouteBounds::Options boundOptions() const {
    RouteBounds::Options b;
    b.threads = options_.threads > 0 ? options_.threads : WorkerPool::hardwareThreads();
    b.table.sectors = options_.table_sectors;
    b.table.max_bytes = static_cast<std::size_t>(options_.table_mb) << 20;
    return b;
  }
  // Returns false when the search must stop.
  // `node`: the evaluation of `prefix` (feasible: at most `allowed` samples failed on it).
  bool visit(std::vector<int>& prefix, const Evaluation& node, std::size_t top_branch) {
    ++nodes_;
    const double fraction = prefix.empty() ? 0.0 : static_cast<double>(top_branch) / candidates_.size();
    ctx_.reportProgress(nodes_, fraction);
    if (ctx_.shouldStop()) return false;

    const std::vector<int> open = unvisitedCandidates(candidates_, prefix);
    RouteBounds::NodeBounds nb;
    if (bounds_) nb = bounds_->evaluate(node, open, ctx_.hasSolution() ? ctx_.bestReward() : -kInf);

    // Every completion's margin is at most the node's (a running minimum): ties with a larger margin can
    // only come from nodes whose margin so far exceeds the best route's (planning/route_score.h). The
    // bounds may know less: the margin at landing of routes that spend at least so much energy. Failures
    // only grow along a path.
    const double margin = node.margin_bound;
    const int failures_lb = node.failures;
    // Lazy return: the route 'prefix + home' earns the node's reward, so it matters only if it could win;
    // 'prefix + rally point' earns it without home's reward.
    const std::vector<int>& ends = ctx_.terminals();
    for (std::size_t t = 0; t < ends.size(); ++t) {
      const double reward = t == 0 ? node.reward : node.reward - home_reward_;
      const bool reachable =
          !bounds_ || (nb.terminal_reachable.empty() ? nb.home_reachable : nb.terminal_reachable[t]);
      const double margin_ub = t == 0 ? std::min(margin, nb.home_margin_bound) : margin;
      if (!reachable || !ctx_.mayImprove(reward, margin_ub, failures_lb)) continue;
      std::vector<int> test = prefix;
      test.push_back(ends[t]);
      ctx_.evaluate(test);
      if (ctx_.shouldStop()) return false;
    }
    if (bounds_ && !ctx_.mayImprove(nb.upper_bound, std::min(margin, nb.margin_bound), failures_lb)) return true;

    // Children most promising first (bound, then margin bound, then reward), so that the incumbent rises
    // early and cuts the rest.
    auto childMargin = [&](std::size_t i) {
      return std::min(margin, nb.child_margin_bound.empty() ? margin : nb.child_margin_bound[i]);
    };
    std::vector<std::size_t> order(open.size());
    std::iota(order.begin(), order.end(), 0);
    const auto& scenario = ctx_.problem().scenario;
    auto reward = [&](std::size_t i) { return scenario.findWaypoint(open[i])->reward; };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (bounds_ && nb.child_bound[a] != nb.child_bound[b]) return nb.child_bound[a] > nb.child_bound[b];
      if (bounds_ && childMargin(a) != childMargin(b)) return childMargin(a) > childMargin(b);
      return reward(a) > reward(b);
    });
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::size_t i = order[k];
      // Sorted by bound and then margin bound, and the best only improves: once one child cannot beat it,
      // none of the rest can.
      if (bounds_ && !ctx_.mayImprove(nb.child_bound[i], childMargin(i), failures_lb)) break;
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
  std::shared_ptr<const ReplanningProblem> problem_;
  const Options& options_;
  std::unique_ptr<SampledBounds> bounds_;
  const std::vector<int>& candidates_;
  double home_reward_;  // forfeited by a route that ends at a rally point
  long nodes_ = 0;
};

}  // namespace

PlanResult ExactPlanner::solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                               ProgressSink* progress) {
  SearchContext ctx(problem, stop, progress, name());
  const bool warm =
      options_.warm_start == Table::On || (options_.warm_start == Table::Auto && !problem->fault_occurred);
  if (warm && options_.bound == Bound::Full && options_.warm_start_calls > 0) {
    AlnsPlanner::Options heuristic;
    heuristic.max_calls = options_.warm_start_calls;
    heuristic.patience = kWarmStartPatience;
    heuristic.threads = options_.threads;
    AlnsPlanner::search(ctx, heuristic, stop);
  }
  Search search(ctx, problem, options_);
  if (!ctx.shouldStop()) search.run();
  return ctx.finish(true, search.nodes());
}

PlannerInfo exactPlannerInfo() {
  PlannerInfo info;
  info.name = "exact";
  info.title = "Branch and bound (exact)";
  info.description =
      "Depth-first branch and bound: one forward leg per child, the return home only when it would beat the "
      "best route so far, and admissible energy and motor-heat bounds that cut branches which cannot; long "
      "searches (planning before take-off) add a completion table that prices the turns and helix circles "
      "of every order. The certified optimum when it completes, at a fraction of the legs of backtracking; "
      "anytime when stopped.";
  info.params = {
      choiceParam("bound", {"full", "none"},
                  "full: prune with the energy and thermal upper bounds; none: only failed legs and "
                  "lazy returns (for testing the bounds)"),
      choiceParam(
          "table", {"auto", "on", "off"},
          "the completion table (exponential in the candidates, built only when it fits table_mb): auto "
          "before take-off, on always, off never"),
      choiceParam(
          "warm_start", {"auto", "on", "off"},
          "run the alns heuristic first for a good incumbent: auto before take-off, on always, off never"),
      intParam("warm_start_calls", 0, 1000000, "400", "simulator calls the warm start may spend"),
      intParam("table_sectors", 1, 360, "24",
               "heading sectors of the table (fewer when the table would not fit)"),
      intParam("table_mb", 1, 65536, "256", "the table's memory cap in MiB"),
      intParam("threads", 0, 256, "0",
               "worker threads of the warm start and the table (0: every hardware thread; results do not "
               "depend on it)")};
  info.exact = true;
  info.make = [](const PlannerParams& params) {
    ExactPlanner::Options o;
    o.bound = params.getChoice("bound") == "none" ? ExactPlanner::Bound::None : ExactPlanner::Bound::Full;
    const std::string table = params.getChoice("table");
    auto choice = [](const std::string& c) {
      return c == "on"    ? ExactPlanner::Table::On
             : c == "off" ? ExactPlanner::Table::Off
                          : ExactPlanner::Table::Auto;
    };
    o.table = choice(table);
    o.warm_start = choice(params.getChoice("warm_start"));
    o.warm_start_calls = params.getInt("warm_start_calls");
    o.threads = static_cast<int>(params.getInt("threads"));
    o.table_sectors = static_cast<int>(params.getInt("table_sectors"));
    o.table_mb = params.getInt("table_mb");
    return std::make_unique<ExactPlanner>(o);
  };
  return info;
}

}  // namespace pdm
