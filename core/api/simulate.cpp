// SPDX-License-Identifier: GPL-3.0-or-later
// pdm::api::simulate: the flight of `pdm simulate` (app/cli/simulate_command.cpp), its JSON and its tables.
#include "pdm/simulate.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "api/api_support.h"
#include "api/scenario_data.h"
#include "io/leg_csv.h"
#include "mission/leg_table.h"
#include "mission/mission_flight.h"
#include "mission/route_no_return.h"
#include "pdm/error.h"
#include "sim/state_indices.h"

namespace pdm::api {
namespace {

const char* eventName(TrajectoryEvent::Type t) {
  switch (t) {
    case TrajectoryEvent::Type::FaultOnset:
      return "fault_onset";
    case TrajectoryEvent::Type::WaypointReached:
      return "waypoint_reached";
    case TrajectoryEvent::Type::Failure:
      return "failure";
  }
  return "";
}

// The columns of `simulate --csv` (io/trajectory_csv.h), one copy of the samples, column by column.
Table trajectoryTable(const Trajectory& t) {
  Table out;
  out.names = {"t_s",           "x_m",           "y_m",          "z_m",          "airspeed_mps",
               "heading_deg",   "gamma_deg",     "bank_deg",     "lift_n",       "drag_n",
               "thrust_n",      "current_a",     "voltage_v",    "soc",          "battery_temp_c",
               "motor1_temp_c", "motor2_temp_c", "energy_index", "health_index", "segment"};
  out.columns.assign(out.names.size(), std::vector<double>(t.samples.size()));
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    const TrajectorySample& s = t.samples[k];
    const double row[] = {
        s.t_s,           s.x_m,           s.y_m,          s.z_m,          s.airspeed_mps,
        s.heading_deg,   s.gamma_deg,     s.bank_deg,     s.lift_n,       s.drag_n,
        s.thrust_n,      s.current_a,     s.voltage_v,    s.soc,          s.battery_temp_c,
        s.motor1_temp_c, s.motor2_temp_c, s.energy_index, s.health_index, static_cast<double>(s.segment)};
    for (std::size_t c = 0; c < out.names.size(); ++c) out.columns[c][k] = row[c];
  }
  return out;
}

// The columns of `simulate --legs` (io/leg_csv.h); an empty cell there is NaN here.
Table legTableColumns(const std::vector<LegRow>& rows) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  Table out;
  out.names = {"from", "to", "duration_s", "energy_wh", "soc_arrival", "motor_temp_arrival_c", "margin"};
  out.columns.assign(out.names.size(), {});
  for (const LegRow& r : rows) {
    const double row[] = {
        r.from_id ? *r.from_id : kNone, static_cast<double>(r.to_id),           r.duration_s, r.energy_wh,
        r.soc_arrival.value_or(kNone),  r.motor_temp_arrival_c.value_or(kNone), r.margin};
    for (std::size_t c = 0; c < out.names.size(); ++c) out.columns[c].push_back(row[c]);
  }
  return out;
}

}  // namespace

Flight simulate(const SimulateRequest& req) {
  const ScenarioData& data = req.scenario.data();
  const pdm::Scenario& scenario = data.scenario;
  if (!req.route.empty()) checkRoute(scenario, req.route);
  const std::shared_ptr<const ReplanningProblem> problem = data.problem();
  Trajectory trajectory;
  RouteOutcome outcome;
  std::shared_ptr<const VehicleModel> model;
  std::vector<FlownLeg> legs;  // after the fault with a route, the whole flight for the initial route
  std::optional<int> first_from;
  pdm::PointOfNoReturn no_return;
  if (!req.route.empty()) {
    model = problem->model;
    trajectory = problem->pre_fault;
    auto sim = problem->makeSimulator();
    outcome = flyRoute(*sim, scenario, problem->start, req.route, &trajectory, &legs);
    if (!problem->fault_occurred) first_from = problem->home_id;
    no_return = pointOfNoReturnAfterFault(*problem, req.route);
  } else {
    model = std::make_shared<const VehicleModel>(missionVehicle(scenario), scenario.home.alt_amsl_m);
    Simulator sim(model, simulatorOptions(scenario));
    outcome = flyInitialRoute(sim, scenario, false, &trajectory, &legs).outcome;
    no_return = pointOfNoReturnOfInitialRoute(*problem);
  }
  const VehicleState& end = outcome.end;
  Flight f;
  f.status = outcome.ok() ? "ok" : "failed";
  if (!outcome.ok()) {
    f.failure = std::string(failureReasonName(outcome.failure));
    f.failure_t_s = outcome.failure_time_s;
  }
  f.reward = end.reward;
  f.visited = end.visited;
  f.duration_s = end.t_s;
  f.max_motor_temp_c = end.max_motor_temp_k - kCelsiusToKelvin;
  f.soc_end = model->battery().soc(end.battery.q_b);
  f.energy_index_end = energyIndex(*model, end);
  f.health_index_end = healthIndex(*model, end);
  f.margin = end.min_margin;
  f.energy_wh = legs.empty() ? 0.0 : energyUsedWh(*model, legs.front().start, end);
  f.point_of_no_return = publicNoReturn(no_return);
  const VehicleParams& v = model->params();
  f.battery = {model->battery().params().qMax / 3600.0, v.capacity_fraction, v.resistance_factor,
               v.fittedCell() ? v.battery_cell_file : std::string("bundled")};
  for (const TrajectoryEvent& e : trajectory.events)
    f.events.push_back(
        {eventName(e.type), e.t_s, e.type == TrajectoryEvent::Type::Failure ? 0 : e.id,
         e.type == TrajectoryEvent::Type::Failure ? std::string(failureReasonName(e.reason)) : ""});
  f.trajectory = trajectoryTable(trajectory);
  f.legs = legTableColumns(legTable(*model, legs, first_from));
  return f;
}

}  // namespace pdm::api
