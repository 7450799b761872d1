// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One rung of the model ladder (docs/planning.md, "The model ladder"): how the evaluator flies a leg and
// judges a state, and what the planners' heuristics and bounds know of what a leg costs. The simulator is
// the top rung (planning/simulator_model.h), the kinematic point the lowest (planning/kinematic_model.h); a
// rung's fast model for heuristics (its LegEstimator and static leg costs) is the rung below it. Planners
// reach a rung only through this interface, via the evaluator (mission/route_evaluator.h) and the search
// context, so none of them knows which one it calls. Costs are in the rung's own unit: joules drawn from
// the pack for the simulator, length for the kinematic point. Made per problem by makeFlightModel()
// (planning/flight_model_factory.h); immutable and thread-safe, with a LegFlyer per thread.
#include <memory>
#include <optional>

#include "mission/heading_sector_costs.h"
#include "mission/leg_cost_matrix.h"
#include "mission/node_bounds.h"
#include "sim/simulator.h"
#include "sim/vehicle_state.h"
#include "sim/waypoint.h"

namespace pdm {

// Flies legs for one thread (a simulator is not thread-safe).
class LegFlyer {
 public:
  virtual ~LegFlyer() = default;
  // The leg from `from` to the waypoint `to`: its end state, or the failure and the state at it.
  virtual LegOutcome fly(const VehicleState& from, const Waypoint& to) = 0;
  // The same in place: `state` becomes the end state (or the state at the failure); returns the failure,
  // with its time in `failure_time_s`. For a path flown leg after leg without copies.
  virtual FailureReason flyInPlace(VehicleState& state, const Waypoint& to, double& failure_time_s) {
    LegOutcome leg = fly(state, to);
    state = std::move(leg.end);
    failure_time_s = leg.failure_time_s;
    return leg.failure;
  }
  [[nodiscard]] virtual long integratorSteps() const = 0;  // so far (0 for a rung without an integrator)
};

// What the fast model says of one leg before anything flies it.
struct LegEstimate {
  bool flyable = false;  // false: the leg cannot be flown at all (stall, thrust)
  double cost = 0.0;     // in the rung's cost unit (for the simulator: energy drawn, internal loss excluded)
  double duration_s = 0.0;
  Kinematics end;  // where the leg ends: at the target, heading along its last straight
};

// A rung's fast leg model for heuristics: the cost of a leg from waypoint `from_id` (LegCostMatrix::kStart:
// the start state), reached in kinematic state `from` (position, heading, airspeed), to waypoint `to_id`.
// Borrows the rung's problem (keep the rung alive while using it); thread-safe.
class LegEstimator {
 public:
  virtual ~LegEstimator() = default;
  [[nodiscard]] virtual Kinematics start() const = 0;  // of the problem's start state
  [[nodiscard]] virtual LegEstimate leg(int from_id, const Kinematics& from, int to_id) const = 0;
};

class FlightModel {
 public:
  virtual ~FlightModel() = default;

  // --- The evaluator's side.
  [[nodiscard]] virtual std::unique_ptr<LegFlyer> makeFlyer() const = 0;
  // Whether legs cost enough that the evaluator keeps the end state of every prefix it flew (the
  // simulator); a rung whose legs are a table look-up is cheaper to fly again.
  [[nodiscard]] virtual bool cachesPrefixes() const = 0;
  // The normalised indices of a state (docs/simulator.md#indices-failure-reward): h_e, the share of the
  // budget left, and h_h.
  [[nodiscard]] virtual double energyIndex(const VehicleState& s) const = 0;
  [[nodiscard]] virtual double healthIndex(const VehicleState& s) const = 0;

  // --- The heuristics' side.
  // The cost a route may still spend from state `s` (the simulator: the pack's energy above its floor).
  [[nodiscard]] virtual double costBudget(const VehicleState& s) const = 0;
  // The share of costBudget() a route can be expected to spend before it fails, until one has failed (the
  // simulator's pack rarely gives its last few per cent; the kinematic point spends all of it).
  [[nodiscard]] virtual double usableBudgetShare() const = 0;
  [[nodiscard]] virtual std::unique_ptr<LegEstimator> makeEstimator() const = 0;
  // Lower bounds on every leg's cost, heading-free (from the start state: from where it is).
  [[nodiscard]] virtual LegCostMatrix legCostLowerBounds() const = 0;
  // The same as tight as the rung can prove them, for the certificate (planning/mission_upper_bound.h). The
  // heuristics keep legCostLowerBounds(): they rank and prune with it, and their figures were measured on it.
  [[nodiscard]] virtual LegCostMatrix certificateLegCosts() const { return legCostLowerBounds(); }
  // The budget those costs are held against, from state `s` (the simulator: costBudget() plus what its
  // count of the pack's own losses allows, planning/pack_loss_bound.h).
  [[nodiscard]] virtual double certificateBudget(const VehicleState& s) const { return costBudget(s); }
  // Lower bounds on every leg's cost by the heading sector it starts in (mission/heading_sector_costs.h), on
  // `threads` threads (the result does not depend on them); std::nullopt where the rung has none (the
  // kinematic point, whose costs do not depend on the heading; the simulator in wind).
  [[nodiscard]] virtual std::optional<HeadingSectorCosts> headingSectorCosts(int /*sectors*/,
                                                                             int /*threads*/) const {
    return std::nullopt;
  }
  // An estimate of every leg's flight time in seconds (the kinematic point: its length, at unit speed).
  [[nodiscard]] virtual LegCostMatrix legTimeEstimates() const = 0;

  // --- The bounds' side: admissible bounds on what a search node can still reach.
  [[nodiscard]] virtual std::unique_ptr<NodeBoundSource> makeBounds(const BoundOptions& options) const = 0;
};

}  // namespace pdm
