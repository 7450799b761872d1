// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/beam_search_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include "planning/flight_time_estimate.h"
#include "planning/route_archive.h"
#include "planning/route_bounds.h"
#include "planning/route_local_search.h"
#include "planning/search_context.h"

namespace pdm {
namespace {

using Options = BeamSearchPlanner::Options;

constexpr double kInf = std::numeric_limits<double>::infinity();
// A prefix that uses (almost) none of the budget would have an unbounded reward rate.
constexpr double kMinMarginUsed = 0.02;
// Children flown per level, as a multiple of the width: the best `width` of them by score form the next beam.
constexpr std::size_t kOversample = 2;

// A prefix with its end state and, once, its bounds; shared between passes.
struct Node {
  std::vector<int> prefix;
  std::shared_ptr<const VehicleState> state;
  std::vector<int> open;                  // candidates not in the prefix, in the problem's order
  RouteBounds::NodeBounds bounds;         // child_bound empty without bounds
  double margin = 0.0;                    // at the last waypoint
};
using NodePtr = std::shared_ptr<const Node>;

struct Ranked {
  NodePtr node;
  double score = 0.0;
};

struct PrefixHash {
  std::size_t operator()(const std::vector<int>& p) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (int id : p) h = (h ^ static_cast<std::size_t>(id)) * 1099511628211ull;
    return h;
  }
};

class Run {
 public:
  Run(SearchContext& ctx, const Options& options, const RouteBounds* bounds)
      : ctx_(ctx),
        bounds_(bounds),
        options_(options),
        problem_(ctx.problem()),
        archive_(ctx),
        times_(ctx.problem()),
        local_(archive_, ctx.problem(), times_, childBound()) {}

  // Passes of doubling width until the widest, a pass that never had to cut the beam, or the stop.
  void run() {
    const std::size_t max_width = static_cast<std::size_t>(std::max(1, options_.max_width));
    std::size_t width = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, options_.width)), max_width);
    int passes = 1;
    for (std::size_t w = width; w < max_width; w *= 2) ++passes;
    for (int pass = 0; !stopped_; ++pass) {
      pass_fraction_ = {static_cast<double>(pass) / passes, 1.0 / passes};
      auto c0 = ctx_.evaluator().counters();
      const bool truncated = beamPass(width);
      auto c1 = ctx_.evaluator().counters();
      if (!stopped_ && options_.local_search) polish();
      auto c2 = ctx_.evaluator().counters();
      if (std::getenv("PDM_BEAM_TRACE"))
        std::fprintf(stderr, "W=%zu beam %ld calls %ld legs -> %.0f; polish %ld calls %ld legs -> %.0f\n", width,
                     c1.calls - c0.calls, c1.legs - c0.legs, ctx_.bestReward(), c2.calls - c1.calls, c2.legs - c1.legs,
                     ctx_.bestReward());
      if (stopped_ || !truncated || width >= max_width) break;
      width = std::min(width * 2, max_width);
    }
  }
  [[nodiscard]] long nodes() const { return nodes_; }

 private:
  // For local search: the bound of `next` after `prefix`, from the prefix's (cached) node.
  RouteLocalSearch::ChildBound childBound() {
    if (!bounds_) return {};
    return [this](const std::vector<int>& prefix, int next) {
      Evaluation e;
      if (!archive_.evaluatePrefix(prefix, e) || !e.feasible) return kInf;   // the move itself will tell
      const NodePtr n = node(prefix, e.end);
      const auto it = std::find(n->open.begin(), n->open.end(), next);
      return it == n->open.end() ? kInf : n->bounds.child_bound[static_cast<std::size_t>(it - n->open.begin())];
    };
  }

  [[nodiscard]] bool beats(double reward) const { return !ctx_.hasSolution() || reward > ctx_.bestReward(); }

  // The node of `prefix` reached in `state`, with its bounds computed on first use.
  NodePtr node(const std::vector<int>& prefix, std::shared_ptr<const VehicleState> state) {
    if (auto it = nodes_by_prefix_.find(prefix); it != nodes_by_prefix_.end()) return it->second;
    auto n = std::make_shared<Node>();
    n->prefix = prefix;
    n->state = std::move(state);
    for (int id : problem_.candidates)
      if (std::find(prefix.begin(), prefix.end(), id) == prefix.end()) n->open.push_back(id);
    if (bounds_) n->bounds = bounds_->evaluate(*n->state, n->open);
    n->margin = archive_.margin(*n->state);
    nodes_by_prefix_.emplace(prefix, n);
    return n;
  }

  // The completion prefix + home, flown only when it would beat the best route (lazy return) and the
  // bounds do not rule the direct return out.
  bool complete(const Node& n) {
    if (!beats(n.state->reward) || (bounds_ && !n.bounds.home_reachable)) return true;
    std::vector<int> route = n.prefix;
    route.push_back(problem_.home_id);
    return archive_.evaluate(route) != nullptr || stop();
  }

  // One beam search from the start state; returns whether it left out something it could not rule out.
  bool beamPass(std::size_t width) {
    const NodePtr root = node({}, std::make_shared<const VehicleState>(problem_.start));
    if (!complete(*root)) return false;
    std::vector<Ranked> beam{{root, 0.0}};
    bool truncated = false;
    for (std::size_t depth = 1; !beam.empty(); ++depth) {
      std::vector<NodePtr> kids;
      static const std::size_t over = std::getenv("PDM_OVER") ? std::atoi(std::getenv("PDM_OVER")) : kOversample;
      if (!expand(beam, width * over, kids, truncated)) return false;
      std::vector<Ranked> next = rank(kids);
      if (next.size() > width) {
        truncated = true;
        next.resize(width);
      }
      beam = std::move(next);
      const double level = static_cast<double>(depth) / static_cast<double>(problem_.candidates.size() + 1);
      ctx_.reportProgress(nodes_, pass_fraction_.first + pass_fraction_.second * level);
    }
    return truncated;
  }

  // Flies the children of the beam, most promising bound first, until `target` feasible ones are found.
  // Children with the same waypoint set and last waypoint lead to the same futures from nearly the same
  // state: only the one with the larger margin stays (a heuristic merge, not a dominance proof).
  bool expand(const std::vector<Ranked>& beam, std::size_t target, std::vector<NodePtr>& kids, bool& truncated) {
    struct Option {
      double bound;
      std::size_t parent, child;
    };
    std::vector<Option> options;
    for (std::size_t p = 0; p < beam.size(); ++p) {
      const Node& n = *beam[p].node;
      for (std::size_t i = 0; i < n.open.size(); ++i) {
        const double b = bounds_ ? n.bounds.child_bound[i] : kInf;
        if (b > -kInf) options.push_back({b, p, i});   // -inf: proved unable to get home
      }
    }
    std::stable_sort(options.begin(), options.end(), [](const Option& a, const Option& b) { return a.bound > b.bound; });
    std::map<std::vector<int>, std::size_t> index;
    for (const Option& o : options) {
      // Sorted by bound and the best reward only rises: no later option can beat it either.
      if (bounds_ && !beats(o.bound)) break;
      if (kids.size() >= target) {
        truncated = true;
        break;
      }
      const Node& parent = *beam[o.parent].node;
      std::vector<int> prefix = parent.prefix;
      prefix.push_back(parent.open[o.child]);
      Evaluation forward;
      if (!archive_.evaluatePrefix(prefix, forward)) return stop();
      ++nodes_;
      if (!forward.feasible) continue;
      const NodePtr kid = node(prefix, forward.end);
      if (bounds_ && !beats(kid->bounds.upper_bound)) continue;
      if (!complete(*kid)) return false;
      std::vector<int> key(parent.prefix);
      std::sort(key.begin(), key.end());
      key.push_back(prefix.back());
      auto [it, inserted] = index.emplace(std::move(key), kids.size());
      if (inserted) {
        kids.push_back(kid);
      } else if (kid->margin > kids[it->second]->margin) {
        kids[it->second] = kid;
      }
      ctx_.reportProgress(nodes_, pass_fraction_.first);
    }
    return true;
  }

  // The next beam's order: the admissible bound of each child blended with reward plus its margin priced at
  // the median reward rate of its level.
  std::vector<Ranked> rank(const std::vector<NodePtr>& kids) const {
    static const double beta = std::getenv("PDM_BEAM_BETA") ? std::atof(std::getenv("PDM_BEAM_BETA")) : 0.5;
    std::vector<double> rates;
    for (const NodePtr& k : kids)
      rates.push_back((k->state->reward - problem_.start.reward) / std::max(kMinMarginUsed, 1.0 - k->margin));
    double rate = 0.0;
    if (!rates.empty()) {
      std::nth_element(rates.begin(), rates.begin() + static_cast<long>(rates.size() / 2), rates.end());
      rate = rates[rates.size() / 2];
    }
    std::vector<Ranked> out;
    for (const NodePtr& k : kids) {
      const double heuristic = k->state->reward + options_.margin_weight * rate * k->margin;
      const double score = bounds_ ? (1.0 - beta) * k->bounds.upper_bound + beta * heuristic : heuristic;
      out.push_back({k, score});
    }
    std::stable_sort(out.begin(), out.end(), [](const Ranked& a, const Ranked& b) { return a.score > b.score; });
    return out;
  }

  // Local search from the best routes with distinct waypoint sets that were not improved before.
  void polish() {
    std::set<std::vector<int>> sets;
    int done = 0;
    for (const RouteArchive::Entry& entry : archive_.best(archive_.feasibleCount())) {
      if (done >= options_.polish) break;
      std::vector<int> set = entry.route;
      std::sort(set.begin(), set.end());
      if (!sets.insert(set).second) continue;
      ++done;
      if (!archive_.markPolished(entry.route)) continue;
      const std::vector<int> best = local_.improve(entry.route);
      archive_.markPolished(best);
      ctx_.reportProgress(nodes_, pass_fraction_.first + pass_fraction_.second);
      if (local_.stopped()) {
        stop();
        return;
      }
    }
  }

  bool stop() {
    stopped_ = true;
    return false;
  }

  SearchContext& ctx_;
  const RouteBounds* bounds_;
  const Options& options_;
  const ReplanningProblem& problem_;
  RouteArchive archive_;
  FlightTimeEstimate times_;
  RouteLocalSearch local_;
  std::unordered_map<std::vector<int>, NodePtr, PrefixHash> nodes_by_prefix_;
  long nodes_ = 0;
  bool stopped_ = false;
  std::pair<double, double> pass_fraction_{0.0, 1.0};   // start and share of the current pass
};

ParamSpec spec(std::string name, ParamSpec::Type type, double min, double max, std::string def,
               std::string help) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = type;
  s.min = min;
  s.max = max;
  s.default_value = std::move(def);
  s.help = std::move(help);
  return s;
}

}  // namespace

PlanResult BeamSearchPlanner::solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                                    ProgressSink* progress) {
  SearchContext ctx(problem, stop, progress, name());
  std::unique_ptr<RouteBounds> bounds;
  if (options_.bounds) bounds = std::make_unique<RouteBounds>(problem);
  Run run(ctx, options_, bounds.get());
  run.run();
  return ctx.finish(false, run.nodes());   // a heuristic never proves optimality
}

BeamSearchPlanner::Options BeamSearchPlanner::optionsFrom(const PlannerParams& p) {
  Options o;
  o.width = static_cast<int>(p.getInt("width"));
  o.max_width = static_cast<int>(p.getInt("max_width"));
  o.local_search = p.getBool("local_search");
  o.polish = static_cast<int>(p.getInt("polish"));
  o.margin_weight = p.getDouble("margin_weight");
  o.bounds = p.getBool("bounds");
  return o;
}

PlannerInfo beamSearchPlannerInfo() {
  using Type = ParamSpec::Type;
  PlannerInfo info;
  info.name = "beam";
  info.title = "Beam search + local search (heuristic)";
  info.description =
      "Beam search over route prefixes on the cached simulator, children ranked by reward plus the energy "
      "and health margin their return home leaves, then insert / replace / reorder local search on the best "
      "routes; repeated with a doubling width. Anytime and deterministic; near-optimal in few legs, no proof.";
  const Options d;
  info.params = {
      spec("width", Type::Int, 1, 4096, std::to_string(d.width), "W, the beam width of the first pass"),
      spec("max_width", Type::Int, 1, 65536, std::to_string(d.max_width),
           "the widest pass; passes double W until they reach it or the beam is never cut"),
      spec("local_search", Type::Bool, 0, 0, d.local_search ? "true" : "false",
           "improve the best routes of every pass by insert, replace, or-opt, swap and 2-opt moves"),
      spec("polish", Type::Int, 0, 100, std::to_string(d.polish),
           "how many of the best routes (distinct waypoint sets) local search starts from after each pass"),
      spec("margin_weight", Type::Double, 0, 100, "1",
           "lambda: weight of the margin term against reward when ranking children (0: reward only)"),
      spec("bounds", Type::Bool, 0, 0, d.bounds ? "true" : "false",
           "skip children that the admissible energy and heat bounds prove cannot beat the best route"),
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
