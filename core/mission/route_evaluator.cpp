// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/route_evaluator.h"

#include "sim/state_indices.h"

namespace pdm {

// Borrows a simulator from the pool for one leg and gives it back.
class RouteEvaluator::SimulatorLease {
 public:
  explicit SimulatorLease(RouteEvaluator& owner) : owner_(owner) {
    {
      std::lock_guard lock(owner_.mutex_);
      if (!owner_.idle_simulators_.empty()) {
        sim_ = std::move(owner_.idle_simulators_.back());
        owner_.idle_simulators_.pop_back();
      }
    }
    if (!sim_) sim_ = owner_.problem_->makeSimulator();
  }
  ~SimulatorLease() {
    std::lock_guard lock(owner_.mutex_);
    owner_.idle_simulators_.push_back(std::move(sim_));
  }
  Simulator& operator*() { return *sim_; }
  Simulator* operator->() { return sim_.get(); }

 private:
  RouteEvaluator& owner_;
  std::unique_ptr<Simulator> sim_;
};

RouteEvaluator::RouteEvaluator(std::shared_ptr<const ReplanningProblem> problem) : problem_(std::move(problem)) {
  auto root = std::make_shared<Node>();
  root->state = std::make_shared<const VehicleState>(problem_->start);
  root_ = root;
  start_energy_index_ = energyIndex(*problem_->model, problem_->start);
  start_health_index_ = healthIndex(*problem_->model, problem_->start);
}

RouteEvaluator::~RouteEvaluator() = default;

std::shared_ptr<const RouteEvaluator::Node> RouteEvaluator::nodeFor(const std::vector<int>& path) {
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

  SimulatorLease sim(*this);
  std::vector<int> key(path.begin(), path.begin() + static_cast<long>(known));
  for (std::size_t k = known; k < path.size(); ++k) {
    auto next = std::make_shared<Node>();
    const Waypoint* target = problem_->findPlace(path[k]);
    const long steps_before = sim->integratorSteps();
    // Landing at a rally point ends the flight: nothing can follow it.
    const bool landed_before = k > 0 && path[k - 1] != problem_->home_id && problem_->isTerminal(path[k - 1]);
    if (!target || landed_before) {
      next->failure = FailureReason::NotHome;
      next->failure_time_s = node->state->t_s;
      next->state = node->state;
    } else {
      LegOutcome leg = sim->flyLeg(*node->state, *target);
      next->failure = leg.failure;
      next->failure_time_s = leg.failure_time_s;
      next->state = std::make_shared<const VehicleState>(std::move(leg.end));
    }
    key.push_back(path[k]);
    {
      std::lock_guard lock(mutex_);
      counters_.legs += target ? 1 : 0;
      counters_.integrator_steps += sim->integratorSteps() - steps_before;
      auto [it, inserted] = cache_.emplace(key, next);
      node = it->second;   // another thread may have cached it first: keep one copy
    }
    if (node->failure != FailureReason::None) break;
  }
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
  e.energy_index_end = energyIndex(*problem_->model, *node.state);
  e.health_index_end = healthIndex(*problem_->model, *node.state);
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
    if (evaluated_.insert(path).second) ++counters_.calls_unique;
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
