// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The replanning problem of the paper (Sections 4, 8; docs/planning.md section 1): the scenario, and the
// state of the vehicle when the first fault is diagnosed, found by flying the initial route until the fault's
// onset. Candidates are the waypoints not yet reached; routes are written as those ids ending at a terminal:
// home, or one of the scenario's rally points
// (docs/formats.md#geofences-and-rally-points-geofence-rally_points), or a kinematic scenario's
// planning.end_id. A kinematic scenario
// (docs/formats.md#the-kinematic-vehicle-and-the-orienteering-literatures-files) has no physics: no vehicle
// model, and the start is home at take-off. Immutable once built and shared (std::shared_ptr<const>) by the
// evaluator and planner threads.
#include <cstdint>
#include <memory>
#include <vector>

#include "mission/scenario.h"
#include "model/vehicle_model.h"
#include "sim/simulator.h"
#include "sim/trajectory.h"
#include "sim/vehicle_state.h"

namespace pdm {

struct ReplanningProblem;

// Risk-aware planning (docs/uncertainty.md section 5): the chance constraint P(failure) <= risk by
// sample-average approximation on K common samples, each a replanning problem of its own
// (uncertainty/sample_set.h); a route is feasible when at most `allowed` = floor(risk K + 1e-9) of them fail.
// Immutable, shared.
struct ChanceConstraint {
  std::vector<std::shared_ptr<const ReplanningProblem>> samples;
  double risk = 0.05;
  int allowed = 0;
  std::uint64_t seed = 1;
  int threads = 1;  // workers of the sampled evaluator (results do not depend on them)
  // The evaluation as before issue 21, the baseline of `pdm bench latency`: every sample of every path and
  // the bounds one sample after another. False (the default): a path whose verdict is all a planner needs
  // stops once more than `allowed` samples failed, and the bounds run on the worker pool
  // (docs/uncertainty.md section 5). The answers are the same either way.
  bool reference = false;
};

struct ReplanningProblem {
  Scenario scenario;
  std::shared_ptr<const VehicleModel> model;  // null for a kinematic scenario
  SimulatorOptions sim_options;
  std::vector<TimedFault> timed_faults;  // every fault with its onset time (leg onsets resolved)
  VehicleState start;                    // at the fault's onset (or mission start when no fault occurs)
  bool fault_occurred = false;
  double fault_time_s = 0.0;
  FailureReason initial_failure =
      FailureReason::None;      // without a fault: how the initial route fails, if it does
  std::vector<int> candidates;  // waypoint ids still to be reached (home and the terminal excluded)
  int home_id = 1;
  // Where a route may end: home first, then the scenario's rally points; for a kinematic scenario only its
  // planning.end_id (docs/formats.md, "Geofences and
  // rally points"). The one place that says so: planners try each where they would end a route
  // (SearchContext::terminals); the evaluator counts a path as complete when it ends at one of them.
  std::vector<int> terminals{1};
  // What a route may name: the scenario's waypoints, then its rally points as landing targets
  // (mission/route_target.h). The index space of the planners' leg tables.
  std::vector<Waypoint> places;
  Trajectory pre_fault;  // the flight from take-off to `start`
  // An uncertainty sample's gusts and process noise from `start` on (nullptr: none; the nominal problem).
  std::shared_ptr<const DisturbancePath> disturbance;
  // Set for risk-aware planning: planners then evaluate every path on these samples.
  std::shared_ptr<const ChanceConstraint> chance;

  // The place with this id (a waypoint or a rally point's landing target); throws std::out_of_range.
  [[nodiscard]] const Waypoint& waypoint(int id) const;
  [[nodiscard]] const Waypoint* findPlace(int id) const;
  [[nodiscard]] bool isTerminal(int id) const;
  // Sets places and terminals from `scenario` (home and its rally points).
  void setPlaces();
  // A simulator configured for this problem (faults set); one per thread. dt_s > 0 replaces the scenario's
  // output interval (denser or sparser recorded curves; the integrator also stops at each output time).
  // Throws std::invalid_argument for a kinematic scenario (no model).
  [[nodiscard]] std::unique_ptr<Simulator> makeSimulator(double dt_s = 0.0) const;
};

// Flies the scenario's initial route up to the first fault. Throws std::invalid_argument for a scenario
// without home or with an initial route that does not start at home (the loader rejects those).
[[nodiscard]] std::shared_ptr<const ReplanningProblem> buildReplanningProblem(const Scenario& scenario);

}  // namespace pdm
