// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Flying whole routes of a scenario with a Simulator: a route of waypoint ids from a state, and the initial
// route from take-off with its faults (leg onsets become times when their leg is planned). Free functions
// over a caller-owned Simulator (one per thread).
#include <vector>

#include "mission/flown_leg.h"
#include "mission/scenario.h"
#include "sim/simulator.h"

namespace pdm {

struct RouteOutcome {
  FailureReason failure = FailureReason::None;
  double failure_time_s = 0.0;
  VehicleState end;
  int legs_flown = 0;
  [[nodiscard]] bool ok() const { return failure == FailureReason::None; }
};

// Simulator options from the scenario's settings, with the forecast wind of its `environment` and its
// geofence, in force from take-off (fence_from_s 0; the replanning problem moves it to the replanning point).
[[nodiscard]] SimulatorOptions simulatorOptions(const Scenario& scenario);
// The vehicle as flown in this scenario: its parameters with the `environment`'s ambient temperature and the
// pack's `battery_health`.
[[nodiscard]] VehicleParams missionVehicle(const Scenario& scenario);
// The fault as the simulator switches it at `onset_s`, growth included.
[[nodiscard]] TimedFault timedFault(const MotorFault& fault, double onset_s, int descriptor = -1);
// Faults whose onset is a mission time.
[[nodiscard]] std::vector<TimedFault> timeOnsetFaults(const Scenario& scenario);

// Flies `ids` in order from `start`; stops at the first failure. Unknown ids (and a rally point before the
// last entry) fail with NotHome; a rally id is flown to as mission/route_target.h says. With `legs`,
// appends each leg flown (the first with from_id 0: it leaves `start`, not a waypoint).
RouteOutcome flyRoute(Simulator& sim, const Scenario& scenario, const VehicleState& start,
                      const std::vector<int>& ids, Trajectory* record = nullptr,
                      std::vector<FlownLeg>* legs = nullptr);

struct InitialFlight {
  RouteOutcome outcome;
  bool stopped_at_fault = false;   // the flight ended at the first fault's onset
  double fault_time_s = 0.0;
  int next_leg = 0;                // index in initial_route of the waypoint being flown to
};

// Flies the initial route from mission start. With `stop_at_first_fault` it ends at the onset of the first
// fault, with the fault applied (the replanning moment). Sets the simulator's timed faults. With `legs`,
// appends each leg flown to its end or failure (a leg cut short at the replanning moment is not one).
InitialFlight flyInitialRoute(Simulator& sim, const Scenario& scenario, bool stop_at_first_fault,
                              Trajectory* record = nullptr, std::vector<FlownLeg>* legs = nullptr);

}  // namespace pdm
