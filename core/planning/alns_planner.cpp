// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/alns_planner.h"

#include <algorithm>
#include <memory>

#include "parallel/worker_pool.h"
#include "pdm/error.h"
#include "planning/alns_walker.h"
#include "planning/search_context.h"
#include "planning/walker_search_params.h"

namespace pdm {
namespace {

// Seeds of the walkers: well apart in SplitMix64's sequence.
std::uint64_t walkerSeed(std::uint64_t seed, int walker) {
  return seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(walker) * 0xD1B54A32D192ED03ull + 1u;
}

// Insertion noise of a restart's constructions, in units of each walker's own: far from the last routes.
constexpr double kRestartNoise = 2.0;
// By default the walkers start over after a sixth of the patience without a better route: walkers that
// have all settled on one local optimum rarely leave it, and a new start costs less than the rounds they
// would spend there (docs/planning.md section 8 gives the measurements).
constexpr long kRestartsPerPatience = 6;
// The exchange descent from the best route comes after a twenty-fourth of the patience without a better
// one (a quarter of the wait for a restart): the walkers' own moves have had their chance to improve it,
// and the descent's few simulator calls are spent once per route that survived them.
constexpr long kDescentsPerPatience = 24;

}  // namespace

std::optional<std::string> AlnsPlanner::Options::problem() const {
  if (restart_after < -1) return std::string("restart_after must be >= -1");
  return walkerSearchProblem(*this);
}

long AlnsPlanner::search(SearchContext& ctx, const Options& o, const StopCondition& stop) {
  if (const auto why = o.problem()) throw ConfigurationError("alns: " + *why, "alns");
  const ReplanningProblem& problem = ctx.problem();
  const std::unique_ptr<LegEstimator> energy = ctx.model().makeEstimator();
  const LegCostMatrix legs = ctx.model().legCostLowerBounds();
  AlnsWalker::Settings settings;
  settings.removal_share = o.removal_share;
  settings.noise = o.noise;
  std::vector<std::unique_ptr<AlnsWalker>> walkers;
  for (int w = 0; w < o.walkers; ++w) {
    // Walkers explore at different strengths: the insertion noise grows with the walker's number.
    AlnsWalker::Settings mine = settings;
    mine.noise = std::min(0.9, settings.noise * (0.5 + 0.5 * w));
    walkers.push_back(std::make_unique<AlnsWalker>(ctx, *energy, legs, stop, walkerSeed(o.seed, w), mine));
  }
  WorkerPool pool(o.threads > 0 ? o.threads : WorkerPool::hardwareThreads());
  const long calls_at_start = ctx.evaluator().counters().calls;
  const long patience =
      o.patience > 0 ? o.patience : 1000 + 100 * static_cast<long>(problem.candidates.size());

  // Feeds what the walkers found to the context in walker order: the same order with any thread count.
  AlnsWalker::Found best_found;  // the best of them, as the context ranks routes
  bool has_found = false;
  auto offer = [&] {
    for (auto& w : walkers)
      for (AlnsWalker::Found& f : w->takeFound()) {
        ctx.offer(f.route, f.evaluation);
        if (!has_found || SearchContext::betterCompletion(f.evaluation, best_found.evaluation)) {
          best_found = std::move(f);
          has_found = true;
        }
      }
  };
  auto outOfBudget = [&] {
    return ctx.shouldStop() ||
           (o.max_calls >= 0 && ctx.evaluator().counters().calls - calls_at_start >= o.max_calls);
  };
  // The first walker builds greedily, the others with their noise.
  pool.parallelFor(walkers.size(), [&](std::size_t i) { walkers[i]->construct(i == 0 ? 0.0 : 1.0); });
  offer();
  long round = 0, quiet = 0;
  const long restart_after = o.restart_after >= 0 ? o.restart_after : patience / kRestartsPerPatience;
  Evaluation best_seen;
  bool has_best = false;
  // Where the walkers have settled, the routes next to the best one by an exchange of waypoints may fly
  // where the model rules them out: once the best route has stood for descend_after rounds, before the
  // walkers start over and before the search ends, the first walker descends by exchanges from it (one
  // walker between rounds, so the same with any thread count), once per best route. True when it found a
  // better one; then the search goes on, the patience counted afresh.
  const long descend_after = std::max(1L, patience / kDescentsPerPatience);
  std::vector<int> descended_from;
  auto descend = [&] {
    if (!o.exchange || !has_found || best_found.route == descended_from) return false;
    descended_from = best_found.route;
    const bool improved = walkers.front()->descend(best_found);
    offer();
    if (improved) {
      best_seen = best_found.evaluation;
      has_best = true;
      quiet = 0;
    }
    return improved;
  };
  while (!outOfBudget()) {
    if (o.rounds > 0 && round >= o.rounds) {
      descend();
      break;
    }
    if (quiet >= patience && !descend()) break;
    if (quiet == descend_after) descend();
    // Every restart_after rounds without a better route (quiet counts them since the last better one).
    if (restart_after > 0 && quiet > 0 && quiet % restart_after == 0 && !descend()) {
      pool.parallelFor(walkers.size(), [&](std::size_t i) { walkers[i]->restart(kRestartNoise); });
      offer();
    }
    ++round;
    pool.parallelFor(walkers.size(), [&](std::size_t i) { walkers[i]->iterate(); });
    offer();
    ctx.reportProgress(round, o.rounds > 0 ? static_cast<double>(round) / o.rounds : -1.0);
    if (std::any_of(walkers.begin(), walkers.end(), [](const auto& w) { return w->stopped(); })) break;
    // The best route over the walkers (ties to the lower walker), and whether it improved.
    const AlnsWalker* leader = nullptr;
    for (const auto& w : walkers)
      if (w->hasBest() &&
          (!leader || SearchContext::betterCompletion(w->best().evaluation, leader->best().evaluation)))
        leader = w.get();
    if (leader && (!has_best || SearchContext::betterCompletion(leader->best().evaluation, best_seen))) {
      best_seen = leader->best().evaluation;
      has_best = true;
      quiet = 0;
    } else {
      ++quiet;
    }
    if (leader && o.sync_every > 0 && round % o.sync_every == 0) {
      const AlnsWalker::Found lead = leader->best();
      for (auto& w : walkers)
        if (w.get() != leader &&
            (!w->hasBest() || SearchContext::betterCompletion(lead.evaluation, w->best().evaluation)))
          w->adopt(lead);
    }
  }
  return round;
}

PlanResult AlnsPlanner::solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                              ProgressSink* progress) {
  SearchContext ctx(problem, stop, progress, name());
  const long rounds = search(ctx, options_, stop);
  return ctx.finish(false, rounds);
}

AlnsPlanner::Options AlnsPlanner::optionsFrom(const PlannerParams& p) {
  Options o;
  readWalkerSearchParams(p, o);
  o.restart_after = p.getInt("restart_after");
  return o;
}

PlannerInfo alnsPlannerInfo() {
  const AlnsPlanner::Options d;
  PlannerInfo info;
  info.name = "alns";
  info.title = "Adaptive large neighbourhood search (heuristic)";
  info.description =
      "For long routes, such as a survey planned before take-off: walkers remove waypoints (at random, the "
      "worst by reward per energy, a stretch, or a cluster) and re-insert the best by reward per joule, "
      "priced "
      "with the simulator's own closed-form leg geometry and checked by the simulator, reorder when that is "
      "cheaper, and accept by simulated annealing. Anytime; deterministic for a seed and walker count, on "
      "any "
      "number of threads.";
  info.params = walkerSearchParams(d, {100000000, "1000 + 100 per candidate", "0.2", "insertion scores"});
  // alns's own, after the shared ones.
  info.params.push_back(
      intParam("restart_after", -1, 100000000, std::to_string(d.restart_after),
               "rounds without a better route after which the walkers start over from new routes, the best "
               "found kept (-1: a sixth of the patience; 0: never)"));
  info.anytime = true;
  info.deterministic = true;
  info.exact = false;
  info.make = [](const PlannerParams& params) {
    return std::make_unique<AlnsPlanner>(AlnsPlanner::optionsFrom(params));
  };
  return info;
}

}  // namespace pdm
