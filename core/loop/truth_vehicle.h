// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The vehicle of a rehearsed flight (docs/mission_loop.md#what-is-simulated): the simulator flying what the decision
// maker commands, with hidden true values. The scenario's `faults` are the schedule that really happens
// (leg onsets resolved on the truth's own flight of the initial route); capacity, resistance, cooling,
// wind, ambient, the take-off state offsets and the gust and noise paths are drawn from the `uncertainty`
// block on the truth stream of the flight's seed (the `truth` block fixes any of the first three), so the
// truth differs from what DX and DM expect. Flies leg by leg on the telemetry grid; a new command takes
// effect at the present mission time. One instance per flight; not thread-safe.
#include <cstdint>
#include <memory>
#include <vector>

#include "loop/truth_sample.h"
#include "mission/replanning_problem.h"
#include "uncertainty/sample_draw.h"

namespace pdm {

class TruthVehicle {
 public:
  // Throws std::invalid_argument for a scenario without home or a sensor rate <= 0.
  TruthVehicle(const Scenario& scenario, std::uint64_t seed, double rate_hz);

  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] bool ended() const { return ended_; }
  [[nodiscard]] bool landed() const { return ended_ && failure_ == FailureReason::None; }
  // Where it landed: home's id, or a rally point's (0 before landing).
  [[nodiscard]] int landedAt() const { return landed() ? landed_at_ : 0; }
  [[nodiscard]] FailureReason failure() const { return failure_; }
  [[nodiscard]] const std::vector<int>& route() const { return route_; }  // still to fly; front = target
  [[nodiscard]] const std::vector<int>& visited() const { return visited_; }
  [[nodiscard]] double reward() const { return reward_; }

  // Flies on to mission time t (or to the end of the flight): appends each telemetry-grid sample with
  // time() < t_k <= t (and the take-off sample on the first call) and each event up to t, in time order.
  void advanceTo(double t_s, std::vector<TruthSample>& samples, std::vector<TruthEvent>& events);
  // From the present mission time on, fly `route` (ids, ending at home). When its first waypoint is the
  // present target, the leg in flight goes on unchanged.
  void command(const std::vector<int>& route);
  // The autopilot's navigation state now: kinematics, waypoints reached and reward (what the autopilot
  // knows; DM replaces the hidden battery and temperatures by its belief).
  [[nodiscard]] VehicleState navigation() { return stateAt(time_); }

  // The hidden values, revealed after the flight.
  [[nodiscard]] const std::vector<TimedFault>& faults() const { return problem_->timed_faults; }
  [[nodiscard]] const SampleDraw& draw() const { return draw_; }
  [[nodiscard]] const ReplanningProblem& problem() const { return *problem_; }

 private:
  void startLeg();
  [[nodiscard]] VehicleState stateAt(double t_s);
  [[nodiscard]] TruthSample truthSample(const TrajectorySample& s, long index) const;

  std::shared_ptr<const ReplanningProblem> problem_;
  std::unique_ptr<Simulator> sim_;
  SampleDraw draw_;
  double dt_s_;
  std::vector<int> route_;
  VehicleState leg_start_;
  bool leg_active_ = false;
  Trajectory leg_record_;
  LegOutcome leg_outcome_;
  std::size_t sample_cursor_ = 0;
  std::size_t event_cursor_ = 0;
  long last_index_ = -1;
  double time_ = 0.0;
  bool ended_ = false;
  FailureReason failure_ = FailureReason::None;
  int landed_at_ = 0;
  std::vector<int> visited_;
  double reward_ = 0.0;
};

}  // namespace pdm
