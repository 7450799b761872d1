// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/mission_flight.h"

#include "mission/route_target.h"

#include <algorithm>
#include <limits>

namespace pdm {

SimulatorOptions simulatorOptions(const Scenario& scenario) {
  SimulatorOptions o;
  o.dt_s = scenario.simulation.dt_s;
  o.tolerance_x_m = scenario.simulation.tolerance_x_m;
  o.tolerance_y_m = scenario.simulation.tolerance_y_m;
  o.tolerance_z_m = scenario.simulation.tolerance_z_m;
  o.home_alt_amsl_m = scenario.home.alt_amsl_m;
  if (scenario.environment && scenario.environment->wind)
    o.wind = WindVector::fromForecast(scenario.environment->wind->speed_mps, scenario.environment->wind->from_deg);
  if (scenario.geofence && !scenario.geofence->empty())
    o.fence = std::make_shared<const FenceGeometry>(*scenario.geofence);
  return o;
}

VehicleParams missionVehicle(const Scenario& scenario) {
  VehicleParams v = scenario.vehicle;
  if (scenario.environment && scenario.environment->ambient_temp_c) v.ambient_temp_c = *scenario.environment->ambient_temp_c;
  if (scenario.battery_health) {
    v.capacity_fraction = scenario.battery_health->capacity_fraction;
    v.resistance_factor = scenario.battery_health->resistance_factor;
  }
  return v;
}

TimedFault timedFault(const MotorFault& fault, double onset_s, int descriptor) {
  TimedFault t;
  t.descriptor = descriptor;
  t.onset_s = onset_s;
  t.motor = fault.motor;
  t.efficiency = fault.efficiency;
  t.magnitude = fault.magnitude;
  t.growth_per_s = fault.growth_per_min / 60.0;
  return t;
}

std::vector<TimedFault> timeOnsetFaults(const Scenario& scenario) {
  std::vector<TimedFault> out;
  for (std::size_t i = 0; i < scenario.faults.size(); ++i) {
    const MotorFault& f = scenario.faults[i];
    if (f.onset.kind == FaultOnset::Kind::Time)
      out.push_back(timedFault(f, f.onset.time_s, static_cast<int>(i)));
  }
  return out;
}

RouteOutcome flyRoute(Simulator& sim, const Scenario& scenario, const VehicleState& start,
                      const std::vector<int>& ids, Trajectory* record, std::vector<FlownLeg>* legs) {
  RouteOutcome out;
  out.end = start;
  int from_id = 0;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int id = ids[k];
    // A rally point ends the flight (the aircraft lands there): one in the middle is not a route.
    const std::optional<Waypoint> w = routeTarget(scenario, id);
    if (!w || (scenario.findRallyPoint(id) && k + 1 < ids.size())) {
      out.failure = FailureReason::NotHome;
      out.failure_time_s = out.end.t_s;
      return out;
    }
    LegOutcome leg = flyLoggedLeg(sim, out.end, *w, from_id, record, legs);
    from_id = id;
    out.end = std::move(leg.end);
    ++out.legs_flown;
    if (!leg.ok()) {
      out.failure = leg.failure;
      out.failure_time_s = leg.failure_time_s;
      return out;
    }
  }
  return out;
}

InitialFlight flyInitialRoute(Simulator& sim, const Scenario& scenario, bool stop_at_first_fault,
                              Trajectory* record, std::vector<FlownLeg>* legs) {
  InitialFlight flight;
  const auto& route = scenario.initial_route;
  std::vector<TimedFault> faults = timeOnsetFaults(scenario);
  sim.setTimedFaults(faults);
  const Waypoint* home = scenario.findWaypoint(route.empty() ? 1 : route.front());
  const Waypoint* first = route.size() > 1 ? scenario.findWaypoint(route[1]) : home;
  if (!home || !first) {
    flight.outcome.failure = FailureReason::NotHome;
    return flight;
  }
  VehicleState state = sim.missionStart(*home, *first);
  auto earliestFault = [&] {
    double t = std::numeric_limits<double>::infinity();
    for (const TimedFault& f : faults) t = std::min(t, f.onset_s);
    return t;
  };

  for (size_t i = 1; i < route.size(); ++i) {
    const Waypoint* target = scenario.findWaypoint(route[i]);
    if (!target) {
      flight.outcome.failure = FailureReason::NotHome;
      break;
    }
    // A fault with its onset on this leg happens at a fraction of the leg's planned flight time.
    bool added = false;
    for (std::size_t j = 0; j < scenario.faults.size(); ++j) {
      const MotorFault& f = scenario.faults[j];
      if (f.onset.kind != FaultOnset::Kind::Leg || f.onset.leg_from != route[i - 1] || f.onset.leg_to != route[i])
        continue;
      const LegPlan plan = sim.planLeg(state, *target);
      faults.push_back(
          timedFault(f, state.t_s + f.onset.fraction * plan.duration_s, static_cast<int>(j)));
      added = true;
    }
    if (added) sim.setTimedFaults(faults);
    flight.next_leg = static_cast<int>(i);

    const double t_fault = earliestFault();
    if (stop_at_first_fault && t_fault >= state.t_s) {
      const LegPlan plan = sim.planLeg(state, *target);
      if (plan.ok() && t_fault <= state.t_s + plan.duration_s) {
        LegOutcome part = sim.flyLegFor(state, *target, t_fault - state.t_s, record);
        flight.outcome.end = std::move(part.end);
        flight.outcome.failure = part.failure;
        flight.outcome.failure_time_s = part.failure_time_s;
        if (!part.ok()) return flight;
        // The replanning moment: the fault is diagnosed at its onset and applied to the state.
        flight.outcome.end.drive = driveAt(faults, scenario.vehicle, t_fault);
        for (const TimedFault& f : faults)
          if (f.onset_s == t_fault && record)
            record->events.push_back({TrajectoryEvent::Type::FaultOnset, t_fault, f.motor, FailureReason::None});
        flight.stopped_at_fault = true;
        flight.fault_time_s = t_fault;
        return flight;
      }
    }
    LegOutcome leg = flyLoggedLeg(sim, state, *target, route[i - 1], record, legs);
    state = std::move(leg.end);
    ++flight.outcome.legs_flown;
    if (!leg.ok()) {
      flight.outcome.failure = leg.failure;
      flight.outcome.failure_time_s = leg.failure_time_s;
      break;
    }
  }
  flight.outcome.end = std::move(state);
  if (flight.outcome.ok() && (route.size() < 2 || route.back() != route.front()))
    flight.outcome.failure = FailureReason::NotHome;
  return flight;
}

}  // namespace pdm
