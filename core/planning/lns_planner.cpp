// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/lns_planner.h"

#include <algorithm>
#include <memory>

#include "parallel/worker_pool.h"
#include "pdm/error.h"
#include "planning/lns_walker.h"
#include "planning/search_context.h"
#include "planning/walker_search_params.h"

namespace pdm {
namespace {

std::uint64_t walkerSeed(std::uint64_t seed, int walker) {
  return seed * 0xD6E8FEB86659FD93ull + static_cast<std::uint64_t>(walker) * 0x9E3779B97F4A7C15ull + 7u;
}

// A refused route's surrogate cost, less this share, is the new capacity.
constexpr double kShrink = 0.02;

}  // namespace

std::optional<std::string> LnsPlanner::Options::problem() const {
  return walkerSearchProblem(*this);
}

long LnsPlanner::search(SearchContext& ctx, const Options& o, const StopCondition& stop) {
  if (const auto why = o.problem()) throw ConfigurationError("lns: " + *why, "lns");
  const ReplanningProblem& problem = ctx.problem();
  const FlightModel& model = ctx.model();
  const SurrogateGraph graph(problem, model);
  const double capacity = model.usableBudgetShare() * model.costBudget(problem.start);
  LnsWalker::Settings settings;
  settings.removal_share = o.removal_share;
  settings.noise = o.noise;
  std::vector<std::unique_ptr<LnsWalker>> walkers;
  for (int w = 0; w < o.walkers; ++w)
    walkers.push_back(std::make_unique<LnsWalker>(graph, capacity, walkerSeed(o.seed, w), settings));
  WorkerPool pool(o.threads > 0 ? o.threads : WorkerPool::hardwareThreads());
  const long calls_at_start = ctx.evaluator().counters().calls;
  const long patience = o.patience > 0 ? o.patience : 2000 + 40 * static_cast<long>(graph.open().size());
  double best_reward = -1.0;
  long quiet = 0;

  // The walkers' better routes, evaluated and offered in walker order: the same with any thread count.
  auto verify = [&] {
    bool better = false;
    for (auto& w : walkers) {
      while (w->improved()) {
        const SurrogateTour& t = w->takeBest();
        std::vector<int> route;
        for (std::size_t v : t.body()) route.push_back(graph.id(v));
        route.push_back(problem.terminals.front());
        const double modelled = t.cost();
        const double reward = t.reward();
        const Evaluation e = ctx.evaluateOnly(route);
        if (e.feasible) {
          ctx.offer(route, e);
          if (reward > best_reward) {
            best_reward = reward;
            better = true;
          }
        } else {
          w->lowerCapacity((1.0 - kShrink) * modelled);
        }
      }
    }
    return better;
  };
  auto outOfBudget = [&] {
    return ctx.shouldStop() || stop.shouldStop(ctx.evaluator().counters()) ||
           (o.max_calls >= 0 && ctx.evaluator().counters().calls - calls_at_start >= o.max_calls);
  };
  pool.parallelFor(walkers.size(), [&](std::size_t i) { walkers[i]->construct(); });
  verify();
  long round = 0;
  while (!outOfBudget()) {
    if (o.rounds > 0 && round >= o.rounds) break;
    if (quiet >= patience) break;
    ++round;
    pool.parallelFor(walkers.size(), [&](std::size_t i) { walkers[i]->iterate(); });
    quiet = verify() ? 0 : quiet + 1;
    ctx.reportProgress(round,
                       o.rounds > 0 ? static_cast<double>(round) / static_cast<double>(o.rounds) : -1.0);
  }
  return round;
}

PlanResult LnsPlanner::solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                             ProgressSink* progress) {
  SearchContext ctx(problem, stop, progress, name());
  const long rounds = search(ctx, options_, stop);
  return ctx.finish(false, rounds);
}

LnsPlanner::Options LnsPlanner::optionsFrom(const PlannerParams& p) {
  Options o;
  readWalkerSearchParams(p, o);
  return o;
}

PlannerInfo lnsPlannerInfo() {
  const LnsPlanner::Options d;
  PlannerInfo info;
  info.name = "lns";
  info.title = "Large neighbourhood search on the fast model (heuristic)";
  info.description =
      "For the orienteering problem at scale (hundreds of waypoints): walkers remove waypoints (at random, "
      "the worst by reward per cost, a stretch, or a cluster), re-insert by reward per cost, shorten the "
      "route by 2-opt and or-opt, swap waypoints for better ones and accept by simulated annealing, all on "
      "the fast "
      "model's leg costs; each better route is checked by the evaluator (on the simulator a refused route "
      "lowers the capacity the search keeps to). Anytime; deterministic for a seed and walker count, on any "
      "number of threads.";
  info.params = walkerSearchParams(d, {1000000000, "2000 + 40 per candidate", "0.25", "insertion ratios"});
  info.anytime = true;
  info.deterministic = true;
  info.exact = false;
  info.make = [](const PlannerParams& params) {
    return std::make_unique<LnsPlanner>(LnsPlanner::optionsFrom(params));
  };
  return info;
}

}  // namespace pdm
