// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The lowest rung of the model ladder (mission/flight_model.h): the kinematic vehicle of docs/formats.md
// ("The kinematic vehicle"), a point that flies straight legs at unit speed, so that its time
// (VehicleState::t_s) is the length flown, in the unit of planning.distance. A leg's cost is its length from
// the scenario's table (mission/point_distance.h); a leg fails (FailureReason::Budget) once the route is
// longer than planning.budget. Its fast model is itself (a leg's length does not depend on the heading) and
// its bounds are planning/kinematic_bounds.h's. A point has no energy store and no temperatures: its energy
// and health indices are 1, so is the margin of every route within the budget — the budget is a limit, not a
// reserve — and routes of equal reward tie (the orienteering problem's optimum is its reward alone). What a
// route leaves of the budget is costBudget() of its end state. Shares the problem; immutable after
// construction, thread-safe.
#include <memory>
#include <unordered_map>
#include <vector>

#include "mission/flight_model.h"
#include "mission/replanning_problem.h"

namespace pdm {

class KinematicModel : public FlightModel {
 public:
  // The problem must be kinematic (scenario.kinematic set).
  explicit KinematicModel(std::shared_ptr<const ReplanningProblem> problem);

  [[nodiscard]] std::unique_ptr<LegFlyer> makeFlyer() const override;
  [[nodiscard]] bool cachesPrefixes() const override { return false; }
  [[nodiscard]] double energyIndex(const VehicleState&) const override { return 1.0; }
  [[nodiscard]] double healthIndex(const VehicleState&) const override { return 1.0; }

  [[nodiscard]] double costBudget(const VehicleState& s) const override { return budget_ - s.t_s; }
  [[nodiscard]] double usableBudgetShare() const override { return 1.0; }
  [[nodiscard]] std::unique_ptr<LegEstimator> makeEstimator() const override;
  [[nodiscard]] LegCostMatrix legCostLowerBounds() const override { return matrix(); }
  [[nodiscard]] LegCostMatrix legTimeEstimates() const override { return matrix(); }

  [[nodiscard]] std::unique_ptr<NodeBoundSource> makeBounds(const BoundOptions& options) const override;

  // The pieces, for the bounds and the tests.
  [[nodiscard]] const ReplanningProblem& problem() const { return *problem_; }
  [[nodiscard]] std::size_t size() const { return n_; }
  // Index in scenario.waypoints of a waypoint id; size() when unknown.
  [[nodiscard]] std::size_t indexOf(int id) const;
  [[nodiscard]] double length(std::size_t from, std::size_t to) const { return lengths_[from * n_ + to]; }
  [[nodiscard]] const std::vector<double>& lengths() const { return lengths_; }
  [[nodiscard]] double budget() const { return budget_; }
  // Whether a route of this length keeps the budget (a rounding allowance of 1e-9 of it).
  [[nodiscard]] bool fits(double length) const { return length <= budget_ + tolerance_; }

 private:
  [[nodiscard]] LegCostMatrix matrix() const;

  std::shared_ptr<const ReplanningProblem> problem_;
  std::size_t n_ = 0;
  std::vector<double> lengths_;  // n x n in the order of scenario.waypoints
  std::unordered_map<int, std::size_t> index_;
  double budget_ = 0.0;
  double tolerance_ = 0.0;
};

}  // namespace pdm
