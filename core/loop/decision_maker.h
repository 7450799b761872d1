// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// DM (docs/mission_loop.md#dm-decisions): replans from the belief with the selected planner (default `beam`)
// at risk, the planning samples being the belief filter's particles (each with a wind and gust path of its
// own), and stores the chosen route's predicted deviation band (dm.deviation_band quantiles of >= 500
// belief samples) in its deviation trigger. Decisions are plain data carrying everything the flight log
// needs; the planner's wall time is kept apart (it is never logged). Deterministic given its inputs (no
// time limit is handed to the planner; results do not depend on `threads`). One per flight; not
// thread-safe.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "loop/band_cache.h"
#include "loop/belief_filter.h"
#include "loop/belief_problem.h"
#include "loop/deviation_trigger.h"
#include "loop/replan_reason.h"
#include "mission/loop_settings.h"
#include "mission/replanning_problem.h"
#include "mission/uncertainty_settings.h"
#include "planning/plan_result.h"
#include "planning/planner_params.h"
#include "planning/stop_condition.h"

namespace pdm {

struct DecisionMakerOptions {
  std::string planner = "beam";
  PlannerParams params;  // the planner's, from the registry (empty: its defaults)
  double risk = 0.05;
  int samples = 100;       // planning samples, from the belief
  int band_samples = 500;  // for the 1st-99th percentile band: ~5 samples beyond each quantile
  int threads = 1;
  std::uint64_t seed = 1;  // the flight's seed: decision d draws its samples from a seed derived from it
  double band_dt_s = 1.0;  // the band's grid: the telemetry interval
  long max_calls = 0;      // a budget of simulator calls per replanning (0: none)
  bool risk_aware = true;  // false: plan on the belief's mean alone (the deterministic planner)
  // false: no band is computed nor stored (the trigger is never armed; lastBand() stays null): for a flight
  // that never consults the trigger (the open loop) and does not record its bands.
  bool bands = true;
  // When set, the first band of the flight (the take-off route's) is looked up here before it is computed:
  // flights of other modes on the same seed and DM world share it (loop/band_cache.h).
  std::shared_ptr<BandCache> first_band_cache;
  StopCondition stop;  // a Cancel of the whole flight also stops a replanning (copies share the token)
  DmSettings dm;
  UncertaintySettings uncertainty;
  [[nodiscard]] bool valid() const {
    return risk > 0.0 && risk < 1.0 && samples >= 1 && band_samples >= 1 && threads >= 1 && band_dt_s > 0.0;
  }
};

struct Decision {
  double t_s = 0.0;
  ReplanReason reason = ReplanReason::FaultDetected;
  BeliefSummary belief;
  bool has_solution = false;                   // false: no route met the risk; DM heads home directly
  std::vector<int> route;                      // ids to fly, ending at home
  PlanStatus status = PlanStatus::Infeasible;  // the planner's (its name only in the flight log)
  double predicted_reward = 0.0;
  int failures = 0;  // of the planning samples, on the chosen route
  int allowed = 0;
  int samples = 0;
  long calls = 0;
  double planner_wall_s = 0.0;  // wall clock: reported by pdm fly --json, never logged
};

class DecisionMaker {
 public:
  // `base`: DM's problem at take-off (no truth fault in its scenario). Throws std::invalid_argument for
  // invalid options or an unknown planner.
  DecisionMaker(std::shared_ptr<const ReplanningProblem> base, DecisionMakerOptions options);

  Decision replan(ReplanReason reason, const VehicleState& nav, const BeliefFilter& belief,
                  const std::optional<KnownFault>& fault);
  // Predicts `route` from `nav` on the belief and stores its band in the trigger (the initial route at
  // take-off; replan() does it for every route it chooses).
  void storeBand(const std::vector<int>& route, const VehicleState& nav, const BeliefFilter& belief,
                 const std::optional<KnownFault>& fault);

  [[nodiscard]] DeviationTrigger& trigger() { return trigger_; }
  // The curves of the band stored last (null before the first).
  [[nodiscard]] std::shared_ptr<const BandedCurves> lastBand() const { return last_band_; }
  [[nodiscard]] const DecisionMakerOptions& options() const { return options_; }
  [[nodiscard]] int decisions() const { return decisions_; }

 private:
  [[nodiscard]] std::uint64_t decisionSeed() const;

  std::shared_ptr<const ReplanningProblem> base_;
  DecisionMakerOptions options_;
  DeviationTrigger trigger_;
  std::shared_ptr<const BandedCurves> last_band_;
  int decisions_ = 0;
  int bands_ = 0;
};

}  // namespace pdm
