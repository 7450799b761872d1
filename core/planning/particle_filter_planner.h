// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Particle filter planner `pf` (paper Algorithm 2, docs/planning.md section 4 with its switches PF1-PF5). K
// particles grow route prefixes over D iterations; each rolls out a random completion, is weighted by the
// objective and resampled. Seeded and reproducible: every particle of every iteration draws from its own
// stream, so the result does not depend on `threads`. solve() may run a few worker threads of its own; one
// solve() at a time per instance.
#include <cstdint>
#include <optional>

#include "planning/planner.h"
#include "planning/planner_registry.h"

namespace pdm {

class ParticleFilterPlanner : public Planner {
 public:
  enum class Weight { LastFeasible, Literal };     // PF2: score of the last feasible / last simulated path
  enum class Extend { UnlessShortFails, Always };  // PF1: extend when l_fail >= 2 / whenever tau is not empty
  enum class Result { BestSeen, Literal };         // PF3: best feasible test path / highest-weight prefix
  enum class Resample { Systematic, Multinomial };  // PF4

  struct Options {
    int particles = 10;  // K
    int iterations = 0;  // D; 0: D = N, the number of candidates (deterministic mode)
    std::uint64_t seed = 1;
    int threads = 1;  // worker threads inside solve(); never changes the result
    Weight weight = Weight::LastFeasible;
    Extend extend = Extend::UnlessShortFails;
    Result result = Result::BestSeen;
    Resample resample = Resample::Systematic;
    // PF5, w = theta_reward R - theta_health C_h - theta_energy C_e; unset: the scenario's planning
    // objective.
    std::optional<double> theta_reward, theta_health, theta_energy;
    // true: an identical test path is integrated once per run (the evaluator's cache); false: every repeat is
    // flown again from the start state, as the paper's simulator did, and its legs are added to `legs`.
    bool memoize = true;
  };

  explicit ParticleFilterPlanner(Options options) : options_(std::move(options)) {}

  [[nodiscard]] std::string name() const override { return "pf"; }
  PlanResult solve(std::shared_ptr<const ReplanningProblem> problem, const StopCondition& stop,
                   ProgressSink* progress) override;

  [[nodiscard]] const Options& options() const { return options_; }
  // Reads the parameters declared by particleFilterPlannerInfo().
  [[nodiscard]] static Options optionsFrom(const PlannerParams& params);

 private:
  Options options_;
};

[[nodiscard]] PlannerInfo particleFilterPlannerInfo();

}  // namespace pdm
