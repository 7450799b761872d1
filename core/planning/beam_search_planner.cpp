// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/beam_search_planner.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include "planning/flight_time_estimate.h"
#include "planning/route_archive.h"
#include "planning/route_bounds.h"
#include "planning/route_local_search.h"
#include "planning/search_context.h"
#include "sim/route_hash.h"

namespace pdm {
namespace {

using Options = BeamSearchPlanner::Options;

constexpr double kInf = std::numeric_limits<double>::infinity();
// A prefix that has used (almost) none of the budget would have an unbounded reward rate.
constexpr double kMinMarginUsed = 0.02;

// A prefix with its evaluation (end state, per sample under risk) and, computed once and shared by every
// pass, its bounds.
struct Node {
  std::vector<int> prefix;
  Evaluation eval;
  std::shared_ptr<const VehicleState> state;  // eval.end: the (representative) end state
  std::vector<int> open;           // candidates not in the prefix, in the problem's order
  RouteBounds::NodeBounds bounds;  // child_bound is empty without bounds
  double margin = 0.0;             // at the last waypoint (RouteArchive::margin)
};
using NodePtr = std::shared_ptr<const Node>;

class Run {
 public:
  Run(SearchContext& ctx, const Options& options, const SampledBounds* bounds)
      : ctx_(ctx),
        options_(options),
        bounds_(bounds),
        problem_(ctx.problem()),
        archive_(ctx),
        times_(ctx.problem()),
        local_(archive_, ctx.problem(), times_, childBound()) {}

  // Passes of doubling width until the widest, a pass that left nothing out, or the stop condition.
  void run() {
    const std::size_t max_width = static_cast<std::size_t>(std::max(1, options_.max_width));
    std::size_t width = std::min(static_cast<std::size_t>(std::max(1, options_.width)), max_width);
    int passes = 1;
    for (std::size_t w = width; w < max_width; w *= 2) ++passes;
    for (int pass = 0; !stopped_; ++pass) {
      pass_start_ = static_cast<double>(pass) / passes;
      pass_share_ = 1.0 / passes;
      const bool complete = beamPass(width);
      if (!stopped_ && options_.local_search) polish();
      if (stopped_) break;
      if (complete) {
        proven_ = true;
        break;
      }
      if (width >= max_width) break;
      width = std::min(width * 2, max_width);
    }
  }
  [[nodiscard]] long nodes() const { return nodes_; }
  // A pass cut nothing and merged nothing: it was a complete branch and bound, like the exact planner.
  [[nodiscard]] bool proven() const { return proven_; }

 private:
  // Whether a route through a node with this reward bound and margin so far could replace the best one
  // (a tie wins with a larger margin, so ties are explored).
  [[nodiscard]] bool mayImprove(double reward_ub, const Evaluation& node) const {
    return ctx_.mayImprove(reward_ub, node.margin_bound, node.failures);
  }
  [[nodiscard]] bool mayImprove(const Evaluation& node) const { return mayImprove(node.reward, node); }

  NodePtr node(const std::vector<int>& prefix, const Evaluation& eval) {
    if (auto it = nodes_by_prefix_.find(prefix); it != nodes_by_prefix_.end()) return it->second;
    auto n = std::make_shared<Node>();
    n->prefix = prefix;
    n->eval = eval;
    n->state = eval.end;
    for (int id : problem_.candidates)
      if (std::find(prefix.begin(), prefix.end(), id) == prefix.end()) n->open.push_back(id);
    if (bounds_) n->bounds = bounds_->evaluate(n->eval, n->open);
    n->margin = archive_.margin(*n->state);
    nodes_by_prefix_.emplace(prefix, n);
    return n;
  }

  // For local search: the bound of `next` after `prefix`, from the prefix's node (its legs are cached).
  RouteLocalSearch::ChildBound childBound() {
    if (!bounds_) return {};
    return [this](const std::vector<int>& prefix, int next) {
      Evaluation e;
      if (!archive_.evaluatePrefix(prefix, e) || !e.feasible) return kInf;  // the move itself will tell
      const NodePtr n = node(prefix, e);
      const auto it = std::find(n->open.begin(), n->open.end(), next);
      return it == n->open.end() ? kInf
                                 : n->bounds.child_bound[static_cast<std::size_t>(it - n->open.begin())];
    };
  }

  // Lazy return: prefix + home is flown only when it would beat the best route and the bounds do not rule
  // the direct return out. False when the search must stop.
  bool complete(const Node& n) {
    // Each terminal: home, and the rally points (whose routes earn no home reward).
    const double home_reward = problem_.waypoint(problem_.home_id).reward;
    for (std::size_t t = 0; t < problem_.terminals.size(); ++t) {
      const double reward = t == 0 ? n.eval.reward : n.eval.reward - home_reward;
      const bool reachable =
          !bounds_ ||
          (n.bounds.terminal_reachable.empty() ? n.bounds.home_reachable : n.bounds.terminal_reachable[t]);
      if (!mayImprove(reward, n.eval) || !reachable) continue;
      std::vector<int> route = n.prefix;
      route.push_back(problem_.terminals[t]);
      if (!archive_.evaluate(route)) return stop();
    }
    return true;
  }

  // One beam search from the start state; true when it cut and merged nothing (so it was exhaustive).
  bool beamPass(std::size_t width) {
    const NodePtr root = node({}, ctx_.evaluatePrefix({}));
    if (!complete(*root)) return false;
    std::vector<NodePtr> beam{root};
    bool exhaustive = true;
    for (std::size_t depth = 1; !beam.empty(); ++depth) {
      std::vector<NodePtr> kids;
      if (!expand(beam, width, kids, exhaustive)) return false;
      rank(kids);
      if (kids.size() > width) {
        exhaustive = false;
        kids.resize(width);
      }
      beam = std::move(kids);
      const double level = static_cast<double>(depth) / static_cast<double>(problem_.candidates.size() + 1);
      progress(pass_start_ + pass_share_ * level);
    }
    return exhaustive;
  }

  // The children of the beam whose leg succeeds. With bounds, the children of all beam nodes are flown in
  // the order of their admissible bounds until `width` succeed: hopeless ones (bound -inf, or no better than
  // the best route) cost no leg. Without bounds every child is flown and rank() keeps the best. Children
  // with the same waypoint set and last waypoint lead to the same futures from nearly the same state: only
  // the one with the larger margin stays (a heuristic merge, not a dominance proof).
  bool expand(const std::vector<NodePtr>& beam, std::size_t width, std::vector<NodePtr>& kids,
              bool& exhaustive) {
    struct Option {
      double bound;
      std::size_t parent, child;
    };
    std::vector<Option> options;
    for (std::size_t p = 0; p < beam.size(); ++p) {
      for (std::size_t i = 0; i < beam[p]->open.size(); ++i) {
        const double b = bounds_ ? beam[p]->bounds.child_bound[i] : kInf;
        if (b > -kInf) options.push_back({b, p, i});
      }
    }
    std::stable_sort(options.begin(), options.end(),
                     [](const Option& a, const Option& b) { return a.bound > b.bound; });
    std::map<std::vector<int>, std::size_t> index;
    for (const Option& o : options) {
      // Sorted, and the best reward only rises: once a bound is below it, none of the rest can win.
      if (bounds_ && ctx_.hasSolution() && o.bound < ctx_.bestReward()) break;
      if (bounds_ && !mayImprove(o.bound, beam[o.parent]->eval)) continue;
      if (bounds_ && kids.size() >= width) {
        exhaustive = false;
        break;
      }
      const Node& parent = *beam[o.parent];
      std::vector<int> prefix = parent.prefix;
      prefix.push_back(parent.open[o.child]);
      Evaluation forward;
      if (!archive_.evaluatePrefix(prefix, forward)) return stop();
      ++nodes_;
      progress(pass_start_);
      if (!forward.feasible) continue;
      const NodePtr kid = node(prefix, forward);
      if (bounds_ && !mayImprove(kid->bounds.upper_bound, kid->eval)) continue;
      if (!complete(*kid)) return false;
      std::vector<int> key(parent.prefix);
      std::sort(key.begin(), key.end());
      key.push_back(prefix.back());
      const auto [it, inserted] = index.emplace(std::move(key), kids.size());
      if (inserted) {
        kids.push_back(kid);
        continue;
      }
      exhaustive = false;
      if (kid->margin > kids[it->second]->margin) kids[it->second] = kid;
    }
    return true;
  }

  // Best first: by the admissible bound (reward plus what the remaining energy and heat budget could buy),
  // then by reward plus the margin priced at the median reward rate of the level (R + lambda rho m); the
  // latter alone without bounds.
  void rank(std::vector<NodePtr>& kids) const {
    std::vector<double> rates;
    for (const NodePtr& k : kids)
      rates.push_back((k->state->reward - problem_.start.reward) / std::max(kMinMarginUsed, 1.0 - k->margin));
    double rate = 0.0;
    if (!rates.empty()) {
      std::nth_element(rates.begin(), rates.begin() + static_cast<long>(rates.size() / 2), rates.end());
      rate = rates[rates.size() / 2];
    }
    const double lambda = options_.margin_weight * rate;
    auto heuristic = [&](const Node& n) { return n.state->reward + lambda * n.margin; };
    std::stable_sort(kids.begin(), kids.end(), [&](const NodePtr& a, const NodePtr& b) {
      if (bounds_ && a->bounds.upper_bound != b->bounds.upper_bound)
        return a->bounds.upper_bound > b->bounds.upper_bound;
      return heuristic(*a) > heuristic(*b);
    });
  }

  // Local search from the best routes with distinct waypoint sets that were not improved before.
  void polish() {
    std::set<std::vector<int>> sets;
    int started = 0;
    for (const RouteArchive::Entry& entry : archive_.best(archive_.feasibleCount())) {
      if (started >= options_.polish) break;
      std::vector<int> set = entry.route;
      std::sort(set.begin(), set.end());
      if (!sets.insert(set).second) continue;
      ++started;
      if (!archive_.markPolished(entry.route)) continue;
      archive_.markPolished(local_.improve(entry.route));
      progress(pass_start_ + pass_share_);
      if (local_.stopped()) {
        stop();
        return;
      }
    }
  }

  // Reports the share done so far, never less than before (a level's depth is only a guess of its share).
  void progress(double fraction) {
    fraction_ = std::clamp(std::max(fraction_, fraction), 0.0, 1.0);
    ctx_.reportProgress(nodes_, fraction_);
  }

  bool stop() {
    stopped_ = true;
    return false;
  }

  SearchContext& ctx_;
  const Options& options_;
  const SampledBounds* bounds_;
  const ReplanningProblem& problem_;
  RouteArchive archive_;
  FlightTimeEstimate times_;
  RouteLocalSearch local_;
  std::unordered_map<std::vector<int>, NodePtr, RouteHash> nodes_by_prefix_;
  long nodes_ = 0;
  bool stopped_ = false;
  bool proven_ = false;
  double pass_start_ = 0.0, pass_share_ = 1.0;  // of the progress fraction
  double fraction_ = 0.0;                       // the last one reported
};

}  // namespace

PlanResult BeamSearchPlanner::solve(std::shared_ptr<const ReplanningProblem> problem,
                                    const StopCondition& stop, ProgressSink* progress) {
  SearchContext ctx(problem, stop, progress, name());
  Run run(ctx, options_, options_.bounds ? &ctx.bounds() : nullptr);
  run.run();
  return ctx.finish(run.proven(), run.nodes());
}

BeamSearchPlanner::Options BeamSearchPlanner::optionsFrom(const PlannerParams& p) {
  Options o;
  o.width = static_cast<int>(p.getInt("width"));
  o.max_width = static_cast<int>(p.getInt("max_width"));
  o.local_search = p.getBool("local_search");
  o.polish = static_cast<int>(p.getInt("polish"));
  o.bounds = p.getBool("bounds");
  o.margin_weight = p.getDouble("margin_weight");
  return o;
}

PlannerInfo beamSearchPlannerInfo() {
  const Options d;
  PlannerInfo info;
  info.name = "beam";
  info.title = "Beam search + local search (heuristic)";
  info.description =
      "Beam search over route prefixes on the cached simulator: the children of each level are flown in the "
      "order of their energy and heat bounds until the beam is full, the return home only when it would "
      "beat the best route; then insert / replace / reorder local search on the best route; repeated with a "
      "doubling width. Anytime and deterministic; near-optimal in few legs, optimal only when a pass cut "
      "nothing.";
  info.params = {
      intParam("width", 1, 4096, std::to_string(d.width), "W, the beam width of the first pass"),
      intParam("max_width", 1, 65536, std::to_string(d.max_width),
               "the widest pass; passes double W until they reach it or a pass cuts nothing"),
      boolParam("local_search", d.local_search,
                "improve the best routes after every pass by insert, replace, or-opt, swap and 2-opt moves"),
      intParam(
          "polish", 0, 100, std::to_string(d.polish),
          "how many of the best routes (distinct waypoint sets) local search starts from after each pass"),
      boolParam(
          "bounds", d.bounds,
          "order and prune children by the admissible energy and heat bounds; false: fly every child and "
          "rank by reward plus margin"),
      doubleParam(
          "margin_weight", 0, 100, "1",
          "lambda in R + lambda rho m, the margin score that ranks children without bounds and breaks "
          "ties of equal bounds (0: reward only)"),
  };
  info.anytime = true;
  info.deterministic = true;
  info.exact = false;
  info.make = [](const PlannerParams& params) {
    return std::make_unique<BeamSearchPlanner>(BeamSearchPlanner::optionsFrom(params));
  };
  return info;
}

}  // namespace pdm
