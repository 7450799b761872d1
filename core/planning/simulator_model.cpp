// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/simulator_model.h"

#include "planning/flight_time_estimate.h"
#include "planning/heading_sector_matrix.h"
#include "planning/leg_energy_matrix.h"
#include "planning/route_bounds.h"
#include "planning/route_energy_model.h"
#include "sim/state_indices.h"

namespace pdm {
namespace {

class SimulatorFlyer : public LegFlyer {
 public:
  explicit SimulatorFlyer(std::unique_ptr<Simulator> sim) : sim_(std::move(sim)) {}
  LegOutcome fly(const VehicleState& from, const Waypoint& to) override { return sim_->flyLeg(from, to); }
  [[nodiscard]] long integratorSteps() const override { return sim_->integratorSteps(); }

 private:
  std::unique_ptr<Simulator> sim_;
};

}  // namespace

std::unique_ptr<LegFlyer> SimulatorModel::makeFlyer() const {
  return std::make_unique<SimulatorFlyer>(problem_->makeSimulator());
}

double SimulatorModel::energyIndex(const VehicleState& s) const {
  return pdm::energyIndex(*problem_->model, s);
}

double SimulatorModel::healthIndex(const VehicleState& s) const {
  return pdm::healthIndex(*problem_->model, s);
}

const BatteryEnergyBudget& SimulatorModel::budget() const {
  std::call_once(budget_once_, [this] {
    budget_ = std::make_unique<BatteryEnergyBudget>(problem_->model->battery(), problem_->start.battery.q_b);
  });
  return *budget_;
}

double SimulatorModel::costBudget(const VehicleState& s) const {
  return budget().energyAbove(s.battery.q_b);
}

std::unique_ptr<LegEstimator> SimulatorModel::makeEstimator() const {
  return std::make_unique<RouteEnergyModel>(*problem_);
}

LegCostMatrix SimulatorModel::legCostLowerBounds() const {
  return legEnergyMatrix(*problem_);
}

const LegCostBound& SimulatorModel::certificateLegs() const {
  std::call_once(certificate_once_, [this] {
    certificate_legs_ = std::make_unique<LegCostBound>(*problem_, LegCostBound::tightest());
  });
  return *certificate_legs_;
}

LegCostMatrix SimulatorModel::certificateLegCosts() const {
  return legEnergyMatrix(*problem_, certificateLegs());
}

double SimulatorModel::certificateBudget(const VehicleState& s) const {
  return costBudget(s) + certificateLegs().packLossAllowance(s);
}

std::optional<HeadingSectorCosts> SimulatorModel::headingSectorCosts(int sectors, int threads) const {
  WorkerPool pool(threads);
  return headingSectorMatrix(*problem_, certificateLegs(), sectors, &pool);
}

LegCostMatrix SimulatorModel::legTimeEstimates() const {
  return FlightTimeEstimate::table(*problem_);
}

std::unique_ptr<NodeBoundSource> SimulatorModel::makeBounds(const BoundOptions& options) const {
  RouteBounds::Options o;
  o.completion_table = options.strong;
  o.table.sectors = options.table_sectors;
  o.table.max_bytes = options.table_max_bytes;
  o.threads = options.threads;
  o.point_first_legs = options.point_first_legs;
  return std::make_unique<RouteBounds>(problem_, o);
}

}  // namespace pdm
