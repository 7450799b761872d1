// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/route_evaluator.h"

#include "planning/flight_model_factory.h"

namespace pdm {
namespace {

// Two independent 64-bit hashes of a path (FNV-1a and a multiply-xorshift mix).
std::pair<std::uint64_t, std::uint64_t> digest(const std::vector<int>& path) {
  std::uint64_t a = 1469598103934665603ull, b = 0x9E3779B97F4A7C15ull ^ path.size();
  for (int id : path) {
    const auto x = static_cast<std::uint64_t>(static_cast<std::uint32_t>(id));
    a = (a ^ x) * 1099511628211ull;
    b = (b ^ (x + 0x632BE59BD9B4E019ull)) * 0xD1B54A32D192ED03ull;
    b ^= b >> 29;
  }
  return {a, b};
}

}  // namespace

// Borrows a leg flyer from the pool for one path and gives it back.
class RouteEvaluator::FlyerLease {
 public:
  explicit FlyerLease(RouteEvaluator& owner) : owner_(owner) {
    {
      std::lock_guard lock(owner_.mutex_);
      if (!owner_.idle_flyers_.empty()) {
        flyer_ = std::move(owner_.idle_flyers_.back());
        owner_.idle_flyers_.pop_back();
      }
    }
    if (!flyer_) flyer_ = owner_.model_->makeFlyer();
  }
  ~FlyerLease() {
    std::lock_guard lock(owner_.mutex_);
    owner_.idle_flyers_.push_back(std::move(flyer_));
  }
  LegFlyer& operator*() { return *flyer_; }
  LegFlyer* operator->() { return flyer_.get(); }

 private:
  RouteEvaluator& owner_;
  std::unique_ptr<LegFlyer> flyer_;
};

RouteEvaluator::RouteEvaluator(std::shared_ptr<const ReplanningProblem> problem)
    : RouteEvaluator(problem, makeFlightModel(problem)) {}

RouteEvaluator::RouteEvaluator(std::shared_ptr<const ReplanningProblem> problem,
                               std::shared_ptr<const FlightModel> model)
    : problem_(std::move(problem)), model_(std::move(model)) {
  auto root = std::make_shared<Node>();
  root->state = std::make_shared<const VehicleState>(problem_->start);
  root_ = root;
  start_energy_index_ = model_->energyIndex(problem_->start);
  start_health_index_ = model_->healthIndex(problem_->start);
  // The places a route may name: waypoints and rally points' landing targets (a hand-built problem may
  // leave places empty: the scenario's waypoints then).
  const auto& places = problem_->places.empty() ? problem_->scenario.waypoints : problem_->places;
  for (const Waypoint& w : places) waypoints_.emplace(w.id, &w);
}

RouteEvaluator::~RouteEvaluator() = default;

const Waypoint* RouteEvaluator::waypoint(int id) const {
  const auto it = waypoints_.find(id);
  return it == waypoints_.end() ? nullptr : it->second;
}

bool RouteEvaluator::landedBefore(const std::vector<int>& path, std::size_t k) const {
  // Landing at a terminal other than home (a rally point, a kinematic end) ends the flight: nothing follows.
  return k > 0 && path[k - 1] != problem_->home_id && problem_->isTerminal(path[k - 1]);
}

std::shared_ptr<const RouteEvaluator::Node> RouteEvaluator::nodeFor(const std::vector<int>& path) {
  if (!model_->cachesPrefixes()) return flyAfresh(path);
  // Longest cached prefix first, then one leg per missing waypoint.
  std::size_t known = 0;
  std::shared_ptr<const Node> node = root_;
  {
    std::lock_guard lock(mutex_);
    std::vector<int> key(path);
    for (std::size_t k = path.size(); k > 0; --k) {
      key.resize(k);
      auto it = cache_.find(key);
      if (it != cache_.end()) {
        node = it->second;
        known = k;
        break;
      }
    }
  }
  if (node->failure != FailureReason::None || known == path.size()) return node;

  FlyerLease flyer(*this);
  std::vector<int> key(path.begin(), path.begin() + static_cast<long>(known));
  for (std::size_t k = known; k < path.size(); ++k) {
    auto next = std::make_shared<Node>();
    const Waypoint* target = waypoint(path[k]);
    const long steps_before = flyer->integratorSteps();
    if (!target || landedBefore(path, k)) {
      next->failure = FailureReason::NotHome;
      next->failure_time_s = node->state->t_s;
      next->state = node->state;
    } else {
      LegOutcome leg = flyer->fly(*node->state, *target);
      next->failure = leg.failure;
      next->failure_time_s = leg.failure_time_s;
      next->state = std::make_shared<const VehicleState>(std::move(leg.end));
    }
    key.push_back(path[k]);
    {
      std::lock_guard lock(mutex_);
      auto [it, inserted] = cache_.emplace(key, next);
      node = it->second;  // another thread may have cached it first: keep one copy
      // A leg two threads flew at once counts once, as the one copy kept: the counts, and a budget of
      // legs, are then the same with any thread count.
      if (inserted) {
        counters_.legs += target ? 1 : 0;
        counters_.integrator_steps += flyer->integratorSteps() - steps_before;
      }
    }
    if (node->failure != FailureReason::None) break;
  }
  return node;
}

std::shared_ptr<const RouteEvaluator::Node> RouteEvaluator::flyAfresh(const std::vector<int>& path) {
  if (path.empty()) return root_;
  auto node = std::make_shared<Node>();
  FlyerLease flyer(*this);
  VehicleState state = problem_->start;
  long legs = 0;
  const long steps_before = flyer->integratorSteps();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Waypoint* target = waypoint(path[k]);
    if (!target || landedBefore(path, k)) {
      node->failure = FailureReason::NotHome;
      node->failure_time_s = state.t_s;
      break;
    }
    ++legs;
    double failure_time_s = 0.0;
    const FailureReason failure = flyer->flyInPlace(state, *target, failure_time_s);
    if (failure != FailureReason::None) {
      node->failure = failure;
      node->failure_time_s = failure_time_s;
      break;
    }
  }
  node->state = std::make_shared<const VehicleState>(std::move(state));
  std::lock_guard lock(mutex_);
  counters_.legs += legs;
  counters_.integrator_steps += flyer->integratorSteps() - steps_before;
  return node;
}

Evaluation RouteEvaluator::toEvaluation(const Node& node, bool ends_home) const {
  Evaluation e;
  e.failure = node.failure;
  e.failure_time_s = node.failure_time_s;
  if (e.failure == FailureReason::None && !ends_home) {
    e.failure = FailureReason::NotHome;
    e.failure_time_s = node.state->t_s;
  }
  e.feasible = e.failure == FailureReason::None;
  e.reward = node.state->reward;
  e.end = node.state;
  e.energy_index_end = model_->energyIndex(*node.state);
  e.health_index_end = model_->healthIndex(*node.state);
  e.margin = node.state->min_margin;
  e.margin_bound = node.state->min_margin;
  e.failures = e.feasible ? 0 : 1;
  e.energy_cost = start_energy_index_ - e.energy_index_end;
  e.health_cost = start_health_index_ - e.health_index_end;
  return e;
}

Evaluation RouteEvaluator::evaluate(const std::vector<int>& path) {
  {
    std::lock_guard lock(mutex_);
    ++counters_.calls;
    counters_.legs_uncached += static_cast<long>(path.size());
    const bool fresh = model_->cachesPrefixes() ? evaluated_.insert(path).second
                                                : evaluated_digests_.insert(digest(path)).second;
    if (fresh) ++counters_.calls_unique;
  }
  const bool ends_home = !path.empty() && problem_->isTerminal(path.back());
  return toEvaluation(*nodeFor(path), ends_home);
}

Evaluation RouteEvaluator::evaluatePrefix(const std::vector<int>& prefix) {
  const auto node = nodeFor(prefix);
  Evaluation e = toEvaluation(*node, true);
  return e;
}

EvaluationCounters RouteEvaluator::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

void RouteEvaluator::resetCounters() {
  std::lock_guard lock(mutex_);
  counters_ = {};
  evaluated_.clear();
  evaluated_digests_.clear();
}

bool RouteEvaluator::knownToFail(const std::vector<int>& path) const {
  std::lock_guard lock(mutex_);
  std::vector<int> key(path);
  for (std::size_t k = path.size(); k > 0; --k) {
    key.resize(k);
    if (auto it = cache_.find(key); it != cache_.end()) return it->second->failure != FailureReason::None;
  }
  return false;
}

std::size_t RouteEvaluator::cachedPrefixes() const {
  std::lock_guard lock(mutex_);
  return cache_.size();
}

}  // namespace pdm
