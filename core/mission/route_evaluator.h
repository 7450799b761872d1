// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The black box the planners call (docs/planning.md section 2): evaluate(path) flies the path after the start
// state of the replanning problem, ending at a terminal (home, a rally point or a kinematic end:
// ReplanningProblem::terminals), and returns feasibility,
// failure, R, C_e, C_h and the end state. It flies with the rung of the model ladder it holds
// (mission/flight_model.h: the simulator, or the kinematic point), which planners never see. With the
// simulator the end states of every prefix are cached, so a one-waypoint extension integrates one new leg
// plus the return; a rung whose legs are a table look-up is flown afresh. Counts calls, unique calls, legs
// flown, the legs an uncached evaluator would fly, and integrator steps. Thread-safe: any number of threads
// may call evaluate() concurrently (the cache is guarded by a mutex; each thread borrows its own leg flyer
// from a pool).
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mission/flight_model.h"
#include "mission/replanning_problem.h"
#include "sim/failure_reason.h"
#include "sim/route_hash.h"
#include "sim/vehicle_state.h"

namespace pdm {

struct DigestHash {
  std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& d) const noexcept {
    return static_cast<std::size_t>(d.first ^ (d.second * 0x9E3779B97F4A7C15ull));
  }
};

struct EvaluationCounters {
  long calls = 0;          // every evaluation asked for (the paper's n)
  long calls_unique = 0;   // distinct paths among them
  long legs = 0;           // legs integrated (a leg cached by two threads at once: once)
  long legs_uncached = 0;  // legs a simulator without caching would integrate for the same calls
  long integrator_steps = 0;
};

// The end states of one path on each uncertainty sample (risk-aware evaluation); `failed[i]` when sample i
// failed on it (its state is then the one at the failure).
struct SampleEnds {
  std::vector<std::shared_ptr<const VehicleState>> states;
  std::vector<bool> failed;
};

struct Evaluation {
  bool feasible = false;
  FailureReason failure = FailureReason::None;
  double failure_time_s = 0.0;
  double reward = 0.0;       // R over the whole mission (feasible), or collected before the failure
  double energy_cost = 0.0;  // C_e: drop of the energy index from the start state
  double health_cost = 0.0;  // C_h: drop of the health index
  double energy_index_end = 0.0;
  double health_index_end = 0.0;
  double margin = 0.0;  // min over the flight from the start state of min(h_e, h_h) (to the failure);
                        // over samples: the smallest among the samples that get home
  std::shared_ptr<const VehicleState> end;  // over samples: a representative (the first that gets home)
  // Risk-aware evaluation (uncertainty/sampled_evaluator.h); one sample and no failure allowed otherwise.
  int samples = 1;
  int failures = 0;  // samples that failed on the path
  // An upper bound on the margin of every completion of the path that is feasible (ties, route_score.h).
  double margin_bound = 0.0;
  std::shared_ptr<const SampleEnds> sample_ends;  // per sample, when there are several
};

class RouteEvaluator {
 public:
  // With the rung planning/flight_model_factory.h chooses for the problem.
  explicit RouteEvaluator(std::shared_ptr<const ReplanningProblem> problem);
  RouteEvaluator(std::shared_ptr<const ReplanningProblem> problem, std::shared_ptr<const FlightModel> model);
  ~RouteEvaluator();

  // `path`: waypoint ids after the start state; a feasible path ends at a terminal (home's reward counts
  // only when it ends at home: mission/route_target.h).
  Evaluation evaluate(const std::vector<int>& path);
  // Flies only the forward legs of `prefix` (no return home): for planners that extend prefixes. Counted
  // in legs, not in calls.
  Evaluation evaluatePrefix(const std::vector<int>& prefix);

  [[nodiscard]] EvaluationCounters counters() const;
  void resetCounters();
  [[nodiscard]] const ReplanningProblem& problem() const { return *problem_; }
  [[nodiscard]] const FlightModel& model() const { return *model_; }
  [[nodiscard]] const std::shared_ptr<const FlightModel>& sharedModel() const { return model_; }
  [[nodiscard]] std::size_t cachedPrefixes() const;
  // Whether the cache already knows that `path` fails (its longest cached prefix failed): no leg flown.
  [[nodiscard]] bool knownToFail(const std::vector<int>& path) const;

 private:
  struct Node {
    FailureReason failure = FailureReason::None;
    double failure_time_s = 0.0;
    std::shared_ptr<const VehicleState> state;
  };
  class FlyerLease;

  std::shared_ptr<const Node> nodeFor(const std::vector<int>& path);
  // Without a prefix cache: every leg of the path, flown from the start.
  std::shared_ptr<const Node> flyAfresh(const std::vector<int>& path);
  Evaluation toEvaluation(const Node& node, bool ends_home) const;
  [[nodiscard]] const Waypoint* waypoint(int id) const;
  [[nodiscard]] bool landedBefore(const std::vector<int>& path, std::size_t k) const;

  std::shared_ptr<const ReplanningProblem> problem_;
  std::shared_ptr<const FlightModel> model_;
  std::unordered_map<int, const Waypoint*> waypoints_;  // by id, into problem_->scenario
  std::shared_ptr<const Node> root_;
  double start_energy_index_ = 0.0;
  double start_health_index_ = 0.0;

  mutable std::mutex mutex_;
  std::unordered_map<std::vector<int>, std::shared_ptr<const Node>, RouteHash> cache_;
  std::unordered_set<std::vector<int>, RouteHash> evaluated_;
  // Without a prefix cache the paths can be long (hundreds of waypoints): the distinct ones are counted
  // by a 128-bit digest instead of being kept.
  std::unordered_set<std::pair<std::uint64_t, std::uint64_t>, DigestHash> evaluated_digests_;
  std::vector<std::unique_ptr<LegFlyer>> idle_flyers_;
  EvaluationCounters counters_;
};

}  // namespace pdm
