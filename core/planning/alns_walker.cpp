// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/alns_walker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/exchange_moves.h"
#include "planning/model_reorder.h"
#include "planning/unvisited_candidates.h"

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kStart = LegCostMatrix::kStart;
// Insertion options priced with the energy model per step (the best by reward per detour second first).
constexpr std::size_t kPriced = 24;
constexpr double kReorderChance = 0.5;
// Annealing temperatures, in units of the mean reward of a waypoint.
constexpr double kHotTemperature = 0.3, kColdTemperature = 0.005;
// Adaptive weights: scores for a new best, a better route, an accepted one; the reaction rate; the period.
// Iterations without a better route of its own after which a walker is kicked, how much of the best route
// the kick removes, and its insertion noise.
constexpr long kStagnation = 250;
constexpr double kKickShare = 0.5, kKickNoise = 0.6;
// The exchange descent's step simulates at most this many exchanges (the model's cheapest first), priced
// within the capacity and this share above it: what a route can spend is not sharp (the battery's end of
// discharge comes with its voltage sag, earlier under a high current, and the spent-to-modelled ratio varies
// by 1-3 % between routes), and a ratio-greedy repair never tries a route the capacity rules out.
constexpr std::size_t kExchangeTries = 8;
constexpr double kExchangeSlack = 0.04;
// Reordering moves (or-opt, 2-opt) made at most on each exchanged route before it is priced.
constexpr int kExchangeReorders = 3;

}  // namespace

AlnsWalker::AlnsWalker(SearchContext& ctx, const LegEstimator& energy, const LegCostMatrix& legs,
                       const StopCondition& stop, std::uint64_t seed, const Settings& settings)
    : ctx_(ctx),
      problem_(ctx.problem()),
      memo_legs_(energy),
      legs_(legs),
      model_(ctx.model()),
      stop_(stop),
      settings_(settings),
      rng_(seed),
      current_(memo_legs_, ctx.problem().terminals.front()) {
  budget_j_ = model_.costBudget(problem_.start);
  // The share of the budget a route is assumed to be able to spend until one runs out.
  failed_spent_j_ = model_.usableBudgetShare() * budget_j_;
  usable_j_ = failed_spent_j_;
  double sum = 0.0;
  for (int id : problem_.candidates) sum += reward(id);
  mean_reward_ = problem_.candidates.empty() ? 1.0 : std::max(1e-9, sum / problem_.candidates.size());
  margin_weight_ = 0.5 * mean_reward_;
}

double AlnsWalker::reward(int id) const {
  const Waypoint* w = problem_.scenario.findWaypoint(id);
  return w ? w->reward : 0.0;
}

std::vector<int> AlnsWalker::unvisited(const std::vector<int>& body) const {
  return unvisitedCandidates(problem_.candidates, body);
}

std::vector<AlnsWalker::Found> AlnsWalker::takeFound() {
  std::vector<Found> out;
  out.swap(found_);
  return out;
}

const Evaluation* AlnsWalker::simulate(const std::vector<int>& body, double model_j) {
  // body + home, and + each rally point where the scenario has them: the best completion stands for the body.
  const Evaluation* best = nullptr;
  std::vector<int> route = body;
  route.push_back(0);
  for (int end : problem_.terminals) {
    route.back() = end;
    const Evaluation* e = simulateRoute(route, model_j);
    if (!e) return nullptr;
    if (!best || SearchContext::betterCompletion(*e, *best)) {
      best = e;
      last_route_ = route;
    }
  }
  return best;
}

const Evaluation* AlnsWalker::simulateRoute(const std::vector<int>& route, double model_j) {
  if (auto it = memo_.find(route); it != memo_.end()) return &it->second;
  // Only the deadline and stop requests are looked at here: budgets of calls or legs are the planner's,
  // between rounds, so that they cut every walker at the same point whatever the thread count.
  if (stopped_ || stop_.shouldStop(EvaluationCounters{})) {
    stopped_ = true;
    return nullptr;
  }
  const auto [it, inserted] = memo_.emplace(route, ctx_.evaluateOnly(route));
  const Evaluation& e = it->second;
  // Calibration: how much budget a modelled joule costs, and how much budget a route can spend.
  if (e.end) {
    const double spent = budget_j_ - model_.costBudget(*e.end);
    if (e.feasible) {
      found_.push_back({route, e});
      if (model_j > 0.0 && std::isfinite(model_j)) kappa_ = std::clamp(spent / model_j, 1.0, 2.0);
      feasible_spent_j_ = std::max(feasible_spent_j_, spent);
    } else if (e.failure == FailureReason::EndOfDischarge || e.failure == FailureReason::Budget) {
      failed_spent_j_ = std::min(failed_spent_j_, spent);
    }
    usable_j_ = std::max(feasible_spent_j_, failed_spent_j_);
  }
  return &e;
}

double AlnsWalker::temperature() const {
  const double phase = static_cast<double>(iteration_ % std::max(1, settings_.cooling_iterations)) /
                       std::max(1, settings_.cooling_iterations);
  return mean_reward_ * kHotTemperature * std::pow(kColdTemperature / kHotTemperature, phase);
}

// Greedy insertion on the model: per step the unvisited waypoints are ranked by reward per joule of detour
// by the heading-free leg bounds (cheap), the best are priced by the energy model at their two cheapest
// places, and the best by reward per joule that the capacity affords is inserted.
std::vector<int> AlnsWalker::insertGreedily(PlannedRoute& plan, double noise) {
  std::vector<int> inserted;
  std::vector<int> pool = unvisited(plan.body());
  struct Option {
    int id;
    std::size_t pos;
    double key;
  };
  std::vector<Option> options;
  while (!pool.empty()) {
    const std::vector<int>& body = plan.body();
    const double floor_j = 0.002 * plan.energy() + 1.0;
    options.clear();
    for (int u : pool) {
      double best[2] = {kInf, kInf};
      std::size_t where[2] = {0, 0};
      for (std::size_t pos = 0; pos <= body.size(); ++pos) {
        const int prev = pos == 0 ? kStart : body[pos - 1];
        const int next = pos == body.size() ? problem_.terminals.front() : body[pos];
        const double detour = legs_.leg(prev, u) + legs_.leg(u, next) - legs_.leg(prev, next);
        if (detour < best[0]) {
          best[1] = best[0], where[1] = where[0];
          best[0] = detour, where[0] = pos;
        } else if (detour < best[1]) {
          best[1] = detour, where[1] = pos;
        }
      }
      for (int k = 0; k < 2; ++k)
        if (best[k] < kInf)
          options.push_back({u, where[k], reward(u) / (std::max(0.0, best[k]) + floor_j) * jitter(noise)});
    }
    const std::size_t priced = std::min(kPriced, options.size());
    std::partial_sort(options.begin(), options.begin() + static_cast<long>(priced), options.end(),
                      [](const Option& a, const Option& b) { return a.key > b.key; });
    const double room = capacity() - plan.energy();
    const Option* pick = nullptr;
    double pick_score = -kInf;
    for (std::size_t k = 0; k < priced; ++k) {
      const double delta = plan.insertionEnergy(options[k].id, options[k].pos);
      if (!(delta <= room)) continue;
      const double score = reward(options[k].id) / std::max(delta, floor_j) * jitter(noise);
      if (score > pick_score) {
        pick_score = score;
        pick = &options[k];
      }
    }
    if (!pick) break;
    std::vector<int> next = body;
    next.insert(next.begin() + static_cast<long>(pick->pos), pick->id);
    inserted.push_back(pick->id);
    pool.erase(std::find(pool.begin(), pool.end(), pick->id));
    plan.set(next);
  }
  return inserted;
}

const Evaluation* AlnsWalker::settle(PlannedRoute& plan, std::vector<int>& inserted) {
  std::size_t drop = 1;
  for (;;) {
    const Evaluation* e = simulate(plan.body(), plan.energy());
    if (!e || e->feasible || inserted.empty()) return e;
    std::vector<int> body = plan.body();
    for (std::size_t k = 0; k < drop && !inserted.empty(); ++k) {
      body.erase(std::find(body.begin(), body.end(), inserted.back()));
      inserted.pop_back();
    }
    plan.set(body);
    drop *= 2;  // a capacity far off needs few tries to reach a route that fits
  }
}

std::vector<int> AlnsWalker::destroy(int op, const PlannedRoute& plan, double share) {
  std::vector<int> body = plan.body();
  if (body.empty()) return body;
  const long most = std::max(1L, std::lround(share * static_cast<double>(body.size())));
  const std::size_t q =
      static_cast<std::size_t>(rng_.uniformInt(1, std::min<long>(most, static_cast<long>(body.size()))));
  std::vector<std::size_t> gone;
  if (op == kRandom) {
    std::vector<std::size_t> idx(body.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    for (std::size_t i = 0; i < q; ++i)
      std::swap(idx[i],
                idx[i + static_cast<std::size_t>(rng_.uniformInt(0, static_cast<long>(idx.size() - i) - 1))]);
    gone.assign(idx.begin(), idx.begin() + static_cast<long>(q));
  } else if (op == kWorst) {
    std::vector<std::pair<double, std::size_t>> ratio;
    for (std::size_t i = 0; i < body.size(); ++i) {
      const double saving = std::max(1.0, plan.removalSaving(i));
      ratio.emplace_back(reward(body[i]) / saving * jitter(settings_.noise), i);
    }
    std::sort(ratio.begin(), ratio.end());
    for (std::size_t i = 0; i < q; ++i) gone.push_back(ratio[i].second);
  } else if (op == kStretch) {
    const std::size_t first =
        static_cast<std::size_t>(rng_.uniformInt(0, static_cast<long>(body.size() - q)));
    for (std::size_t i = 0; i < q; ++i) gone.push_back(first + i);
  } else {
    const std::size_t seed = static_cast<std::size_t>(rng_.uniformInt(0, static_cast<long>(body.size()) - 1));
    const Waypoint& c = problem_.waypoint(body[seed]);
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t i = 0; i < body.size(); ++i) {
      const Waypoint& w = problem_.waypoint(body[i]);
      near.emplace_back(std::hypot(w.x_m - c.x_m, w.y_m - c.y_m), i);
    }
    std::sort(near.begin(), near.end());
    for (std::size_t i = 0; i < q; ++i) gone.push_back(near[i].second);
  }
  std::sort(gone.rbegin(), gone.rend());
  for (std::size_t i : gone) body.erase(body.begin() + static_cast<long>(i));
  return body;
}

void AlnsWalker::construct(double noise_scale) {
  PlannedRoute plan(memo_legs_, problem_.terminals.front());
  const Evaluation* home = simulate({}, plan.energy());
  if (!home) return;
  const std::vector<int> direct = last_route_;  // straight to home (or to the best rally point)
  std::vector<int> inserted = insertGreedily(plan, settings_.noise * noise_scale);
  const Evaluation* e = settle(plan, inserted);
  if (e && e->feasible) {
    adopt({last_route_, *e});
  } else if (home->feasible) {
    adopt({direct, *home});
  }
}

// Long without a better route: a large random perturbation of the best, accepted whatever it earns, and a
// fresh annealing cycle.
void AlnsWalker::restart(double noise_scale) {
  has_current_ = false;
  has_best_ = false;  // construct() adopts its route as the new best
  iteration_ = 0;
  since_best_ = 0;
  // Insertion scores stay positive: the factor 1 +- noise keeps above 0.1.
  construct(settings_.noise > 0.0 ? std::min(noise_scale, 0.9 / settings_.noise) : noise_scale);
}

void AlnsWalker::kick() {
  since_best_ = 0;
  iteration_ = 0;
  PlannedRoute plan = current_.plan;
  plan.set(std::vector<int>(best_.route.begin(), best_.route.end() - 1));
  plan.set(destroy(kRandom, plan, kKickShare));
  std::vector<int> inserted = insertGreedily(plan, kKickNoise);
  const Evaluation* e = settle(plan, inserted);
  if (!e || !e->feasible) return;
  current_.plan = plan;
  current_.eval = *e;
}

// The exchange descent: each step simulates the model's cheapest exchanges of the route reached (within
// the capacity and its slack) until one is better, until none is; a walker that found a better route
// continues from it.
bool AlnsWalker::descend(const Found& start) {
  Found at = start;
  bool improved = false;
  while (!stopped_) {
    const std::vector<int> body(at.route.begin(), at.route.end() - 1);
    PlannedRoute plan = current_.plan;
    plan.set(body);
    const std::vector<ExchangeMove> moves = exchangeMoves(
        plan, unvisited(body), [this](int id) { return reward(id); },
        [this](PlannedRoute& p) {
          for (int k = 0; k < kExchangeReorders && reorderOnModel(p, legs_, problem_.terminals.front());
               ++k) {
          }
        },
        capacity() * (1.0 + kExchangeSlack), kExchangeTries);
    bool step = false;
    for (const ExchangeMove& m : moves) {
      plan.set(m.body);
      const Evaluation* e = simulate(m.body, plan.energy());
      if (!e) break;
      // Better as the planner ranks routes (feasible, reward, failures, margin), so that a descent never
      // undoes another.
      if (SearchContext::betterCompletion(*e, at.evaluation)) {
        at = {last_route_, *e};
        step = improved = true;
        break;
      }
    }
    if (!step) break;
  }
  if (improved) {
    current_.plan.set(std::vector<int>(at.route.begin(), at.route.end() - 1));
    current_.eval = at.evaluation;
    best_ = at;  // the best a walker has is the best it met, as the planner ranks them, from here on
    has_best_ = true;
  }
  return improved;
}

void AlnsWalker::adopt(const Found& found) {
  current_.plan.set(std::vector<int>(found.route.begin(), found.route.end() - 1));
  current_.eval = found.evaluation;
  has_current_ = true;
  if (!has_best_ || objective(found.evaluation) > objective(best_.evaluation)) {
    best_ = found;
    has_best_ = true;
  }
}

void AlnsWalker::iterate() {
  if (stopped_ || !has_current_) return;
  ++iteration_;
  if (++since_best_ > kStagnation) {
    kick();
    return;
  }
  const int op = weights_.draw(rng_);

  PlannedRoute plan = current_.plan;
  std::vector<int> inserted;
  // A repair that rebuilds the same route is tried once more from a wider random removal.
  for (int attempt = 0; attempt < 2; ++attempt) {
    plan = current_.plan;
    plan.set(destroy(attempt == 0 ? op : kRandom, plan, settings_.removal_share * (attempt + 1)));
    inserted = insertGreedily(plan, settings_.noise * (attempt + 1));
    if (rng_.uniform01() < kReorderChance && reorderOnModel(plan, legs_, problem_.terminals.front())) {
      const std::vector<int> more = insertGreedily(plan, settings_.noise);
      inserted.insert(inserted.end(), more.begin(), more.end());
    }
    if (plan.body() != current_.plan.body()) break;
  }
  if (plan.body() == current_.plan.body()) return;
  // The route's reward is known without the simulator: skip it when even the best margin would be refused.
  const double f_now = objective(current_.eval);
  const double threshold = f_now + temperature() * std::log(std::max(1e-300, rng_.uniform01()));
  double r = problem_.start.reward;
  for (int id : plan.body()) r += reward(id);
  if (r + margin_weight_ < threshold) return;
  const Evaluation* e = settle(plan, inserted);
  if (!e || !e->feasible) return;
  const double f = objective(*e);
  if (f <= f_now && f < threshold) return;
  const bool best = !has_best_ || f > objective(best_.evaluation);
  weights_.credit(op, best        ? Weights::Move::Best
                      : f > f_now ? Weights::Move::Better
                                  : Weights::Move::Accepted);
  current_.plan = plan;
  current_.eval = *e;
  if (best) since_best_ = 0;
  if (best) {
    best_ = {last_route_, *e};
    has_best_ = true;
  }
  weights_.endIteration(iteration_);
}

}  // namespace pdm
