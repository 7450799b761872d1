// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The top rung of the model ladder (mission/flight_model.h): the simulator. Legs are flown by the CVODE
// simulator configured for the problem (faults, disturbances); costs are joules drawn from the pack; the
// fast model below it is the kinematic energy model (planning/route_energy_model.h) with the heading-free
// leg energy bounds (planning/leg_energy_matrix.h); the bounds are planning/route_bounds.h's. Shares the
// problem; the battery's energy budget is built on first use. Thread-safe.
#include <memory>
#include <mutex>

#include "mission/flight_model.h"
#include "mission/replanning_problem.h"
#include "planning/battery_energy_budget.h"
#include "planning/leg_cost_bound.h"

namespace pdm {

class SimulatorModel : public FlightModel {
 public:
  explicit SimulatorModel(std::shared_ptr<const ReplanningProblem> problem) : problem_(std::move(problem)) {}

  [[nodiscard]] std::unique_ptr<LegFlyer> makeFlyer() const override;
  [[nodiscard]] bool cachesPrefixes() const override { return true; }
  [[nodiscard]] double energyIndex(const VehicleState& s) const override;
  [[nodiscard]] double healthIndex(const VehicleState& s) const override;

  // The pack's energy above its floor (planning/battery_energy_budget.h), joules.
  [[nodiscard]] double costBudget(const VehicleState& s) const override;
  [[nodiscard]] double usableBudgetShare() const override { return kUsableShare; }
  [[nodiscard]] std::unique_ptr<LegEstimator> makeEstimator() const override;
  [[nodiscard]] LegCostMatrix legCostLowerBounds() const override;
  [[nodiscard]] LegCostMatrix certificateLegCosts() const override;
  [[nodiscard]] double certificateBudget(const VehicleState& s) const override;
  [[nodiscard]] LegCostMatrix legTimeEstimates() const override;
  // planning/heading_sector_matrix.h (calm air only).
  [[nodiscard]] std::optional<HeadingSectorCosts> headingSectorCosts(int sectors, int threads) const override;

  [[nodiscard]] std::unique_ptr<NodeBoundSource> makeBounds(const BoundOptions& options) const override;

  // A route rarely spends the last few per cent of the energy bound before the voltage gives out.
  static constexpr double kUsableShare = 0.97;

 private:
  [[nodiscard]] const BatteryEnergyBudget& budget() const;
  // The certificate's leg bound (LegCostBound::tightest()): its costs, sector costs and budget allowance
  // must come from one and the same bound.
  [[nodiscard]] const LegCostBound& certificateLegs() const;

  std::shared_ptr<const ReplanningProblem> problem_;
  mutable std::once_flag budget_once_;
  mutable std::unique_ptr<BatteryEnergyBudget> budget_;
  mutable std::once_flag certificate_once_;
  mutable std::unique_ptr<LegCostBound> certificate_legs_;
};

}  // namespace pdm
