// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/kinematic_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mission/point_distance.h"
#include "pdm/error.h"
#include "planning/kinematic_bounds.h"

namespace pdm {
namespace {

// Flies the point: a table look-up per leg.
class KinematicFlyer : public LegFlyer {
 public:
  explicit KinematicFlyer(const KinematicModel& model) : model_(model) {}

  LegOutcome fly(const VehicleState& from, const Waypoint& to) override {
    LegOutcome out;
    out.end = from;
    out.failure = advance(out.end, to, out.failure_time_s);
    return out;
  }
  FailureReason flyInPlace(VehicleState& state, const Waypoint& to, double& failure_time_s) override {
    return advance(state, to, failure_time_s);
  }
  [[nodiscard]] long integratorSteps() const override { return 0; }

 private:
  FailureReason advance(VehicleState& s, const Waypoint& to, double& failure_time_s) const {
    const std::size_t a = model_.indexOf(s.last_waypoint_id), b = model_.indexOf(to.id);
    const double dx = to.x_m - s.x_m, dy = to.y_m - s.y_m, dz = to.z_m - s.z_m;
    const double length =
        a < model_.size() && b < model_.size() ? model_.length(a, b) : std::hypot(dx, dy, dz);
    if (!model_.fits(s.t_s + length)) {
      // The budget runs out part way along the leg: the point stops there.
      const double f = length > 0.0 ? std::clamp((model_.budget() - s.t_s) / length, 0.0, 1.0) : 0.0;
      s.x_m += f * dx;
      s.y_m += f * dy;
      s.z_m += f * dz;
      s.t_s = std::max(s.t_s, model_.budget());
      failure_time_s = s.t_s;
      return FailureReason::Budget;
    }
    if (dx != 0.0 || dy != 0.0) s.heading_rad = std::atan2(dy, dx);
    s.x_m = to.x_m;
    s.y_m = to.y_m;
    s.z_m = to.z_m;
    s.t_s += length;
    s.last_waypoint_id = to.id;
    if (!s.hasVisited(to.id)) {
      s.visited.push_back(to.id);
      s.reward += to.reward;
    }
    return FailureReason::None;
  }

  const KinematicModel& model_;
};

// The fast model is the point itself: the length of the leg from the waypoint it left.
class KinematicEstimator : public LegEstimator {
 public:
  explicit KinematicEstimator(const KinematicModel& model) : model_(model) {}
  [[nodiscard]] Kinematics start() const override { return model_.problem().start.kinematics(); }
  [[nodiscard]] LegEstimate leg(int from_id, const Kinematics& from, int to_id) const override {
    LegEstimate e;
    const std::size_t a =
        model_.indexOf(from_id == LegCostMatrix::kStart ? model_.problem().home_id : from_id);
    const std::size_t b = model_.indexOf(to_id);
    if (a >= model_.size() || b >= model_.size()) return e;
    const Waypoint& to = model_.problem().scenario.waypoints[b];
    e.flyable = true;
    e.cost = e.duration_s = model_.length(a, b);
    e.end = from;
    if (to.x_m != from.x_m || to.y_m != from.y_m)
      e.end.heading_rad = std::atan2(to.y_m - from.y_m, to.x_m - from.x_m);
    e.end.x_m = to.x_m;
    e.end.y_m = to.y_m;
    e.end.z_m = to.z_m;
    return e;
  }

 private:
  const KinematicModel& model_;
};

}  // namespace

KinematicModel::KinematicModel(std::shared_ptr<const ReplanningProblem> problem)
    : problem_(std::move(problem)) {
  const Scenario& s = problem_->scenario;
  if (!s.kinematic) throw ConfigurationError("KinematicModel: the scenario's vehicle is not kinematic", "/vehicle");
  n_ = s.waypoints.size();
  lengths_ = legLengthTable(s);
  for (std::size_t i = 0; i < n_; ++i) index_.emplace(s.waypoints[i].id, i);
  budget_ = s.kinematic->budget;
  tolerance_ = 1e-9 * std::max(1.0, std::abs(budget_));
}

std::size_t KinematicModel::indexOf(int id) const {
  const auto it = index_.find(id);
  return it == index_.end() ? n_ : it->second;
}

std::unique_ptr<LegFlyer> KinematicModel::makeFlyer() const {
  return std::make_unique<KinematicFlyer>(*this);
}

std::unique_ptr<LegEstimator> KinematicModel::makeEstimator() const {
  return std::make_unique<KinematicEstimator>(*this);
}

// Row and column 0: the start, which is home.
LegCostMatrix KinematicModel::matrix() const {
  const std::size_t rows = n_ + 1;
  const std::size_t home = indexOf(problem_->home_id);
  std::vector<int> ids;
  for (const Waypoint& w : problem_->scenario.waypoints) ids.push_back(w.id);
  std::vector<double> values(rows * rows, 0.0);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 1; j < rows; ++j) {
      const std::size_t from = i == 0 ? home : i - 1;
      values[i * rows + j] = length(from, j - 1);
    }
  return LegCostMatrix(ids, std::move(values));
}

std::unique_ptr<NodeBoundSource> KinematicModel::makeBounds(const BoundOptions& options) const {
  return std::make_unique<KinematicBounds>(*this, options);
}

}  // namespace pdm
