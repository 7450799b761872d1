// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulate_command.h"

#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/leg_csv.h"
#include "io/trajectory_csv.h"
#include "mission/leg_table.h"
#include "mission/mission_flight.h"
#include "mission/replanning_problem.h"
#include "mission/route_no_return.h"
#include "model/vehicle_model.h"
#include "no_return_report.h"
#include "scenario_argument.h"
#include "sim/state_indices.h"

namespace pdm::cli {
namespace {

struct SimulateArgs {
  std::string scenario;
  std::string route;
  bool initial = false;
  std::string csv;
  std::string legs;
  bool json = false;
};

const char* eventName(TrajectoryEvent::Type t) {
  switch (t) {
    case TrajectoryEvent::Type::FaultOnset: return "fault_onset";
    case TrajectoryEvent::Type::WaypointReached: return "waypoint_reached";
    case TrajectoryEvent::Type::Failure: return "failure";
  }
  return "";
}

nlohmann::json report(const VehicleModel& model, const RouteOutcome& outcome, const Trajectory& trajectory) {
  const VehicleState& end = outcome.end;
  nlohmann::json j;
  j["status"] = outcome.ok() ? "ok" : "failed";
  j["failure"] = outcome.ok() ? nlohmann::json(nullptr)
                              : nlohmann::json{{"reason", failureReasonName(outcome.failure)},
                                               {"t_s", outcome.failure_time_s}};
  j["reward"] = end.reward;
  j["visited"] = end.visited;
  j["duration_s"] = end.t_s;
  j["max_motor_temp_c"] = end.max_motor_temp_k - kCelsiusToKelvin;
  j["soc_end"] = model.battery().soc(end.battery.q_b);
  j["energy_index_end"] = energyIndex(model, end);
  j["health_index_end"] = healthIndex(model, end);
  j["margin"] = end.min_margin;  // from the replanning start (from take-off for the initial route)
  nlohmann::json events = nlohmann::json::array();
  for (const TrajectoryEvent& e : trajectory.events) {
    nlohmann::json ev{{"type", eventName(e.type)}, {"t_s", e.t_s}};
    if (e.type == TrajectoryEvent::Type::Failure) {
      ev["reason"] = failureReasonName(e.reason);
    } else {
      ev["id"] = e.id;
    }
    events.push_back(ev);
  }
  j["events"] = events;
  // The pack flown (docs/battery.md): its capacity (qMax) after the scenario's battery_health.
  const VehicleParams& v = model.params();
  j["battery"] = {{"capacity_ah", model.battery().params().qMax / 3600.0},
                  {"capacity_fraction", v.capacity_fraction},
                  {"resistance_factor", v.resistance_factor},
                  {"cell", v.fittedCell() ? v.battery_cell_file : std::string("bundled")}};
  return j;
}

void printSummary(const nlohmann::json& j, const std::string& what) {
  std::cout << what << ": " << j["status"].get<std::string>();
  if (!j["failure"].is_null())
    std::cout << " (" << j["failure"]["reason"].get<std::string>() << " at t = " << j["failure"]["t_s"].get<double>()
              << " s)";
  std::cout << "\n  reward " << j["reward"].get<double>() << ", visited " << j["visited"].dump()
            << "\n  duration " << j["duration_s"].get<double>() << " s, highest motor temperature "
            << j["max_motor_temp_c"].get<double>() << " C, SoC at end " << j["soc_end"].get<double>()
            << "\n  energy index " << j["energy_index_end"].get<double>() << ", health index "
            << j["health_index_end"].get<double>() << "\n  energy used " << j["energy_wh"].get<double>()
            << " Wh, margin " << j["margin"].get<double>() << "\n  battery "
            << j["battery"]["capacity_ah"].get<double>() << " Ah (cell " << j["battery"]["cell"].get<std::string>()
            << ", capacity x " << j["battery"]["capacity_fraction"].get<double>() << ", resistance x "
            << j["battery"]["resistance_factor"].get<double>() << ")\n";
}

bool writeFile(const std::string& path, const char* option, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(path, std::ios::binary);
  if (out) write(out);
  if (!out) std::cerr << "pdm simulate: " << option << ": cannot write " << path << "\n";
  return static_cast<bool>(out);
}

int run(const SimulateArgs& a) {
  const auto scenario = loadScenarioOrReport(a.scenario, "simulate");
  if (!scenario) return kExitBadInput;
  std::optional<std::vector<int>> route;
  if (!a.route.empty()) {
    std::string error;
    route = parseRouteList(a.route, &error);
    if (!route) {
      std::cerr << "pdm simulate: --route: " << error << "\n";
      return kExitBadInput;
    }
    if (auto problem = routeProblem(*scenario, *route)) {
      std::cerr << "pdm simulate: --route: " << *problem << "\n";
      return kExitBadInput;
    }
  }

  Trajectory trajectory;
  RouteOutcome outcome;
  std::string what;
  std::shared_ptr<const VehicleModel> model;
  // The legs, the energy and the point of no return cover the span of `margin`: after the fault with
  // --route, the whole flight for the initial route.
  std::vector<FlownLeg> legs;
  std::optional<int> first_from;
  PointOfNoReturn no_return;
  std::vector<LandingNoReturn> fields;  // the same toward each rally point
  const auto problem = buildReplanningProblem(*scenario);
  if (route) {
    model = problem->model;
    trajectory = problem->pre_fault;
    auto sim = problem->makeSimulator();
    outcome = flyRoute(*sim, *scenario, problem->start, *route, &trajectory, &legs);
    if (!problem->fault_occurred) first_from = problem->home_id;
    no_return = pointOfNoReturnAfterFault(*problem, *route);
    fields = rallyPointsOfNoReturn(*problem, *route);
    what = "route " + a.route + (problem->fault_occurred ? " after the fault" : " from take-off");
  } else {
    model = std::make_shared<const VehicleModel>(missionVehicle(*scenario), scenario->home.alt_amsl_m);
    Simulator sim(model, simulatorOptions(*scenario));
    outcome = flyInitialRoute(sim, *scenario, false, &trajectory, &legs).outcome;
    no_return = pointOfNoReturnOfInitialRoute(*problem);
    what = "initial route";
  }
  const std::vector<LegRow> rows = legTable(*model, legs, first_from);

  if (!a.csv.empty() &&
      !writeFile(a.csv, "--csv", [&](std::ostream& out) { writeTrajectoryCsv(trajectory, out); }))
    return kExitBadInput;
  if (!a.legs.empty() && !writeFile(a.legs, "--legs", [&](std::ostream& out) { writeLegCsv(rows, out); }))
    return kExitBadInput;
  nlohmann::json j = report(*model, outcome, trajectory);
  j["energy_wh"] = legs.empty() ? 0.0 : energyUsedWh(*model, legs.front().start, outcome.end);
  j["point_of_no_return"] = pointOfNoReturnJson(no_return);
  if (!fields.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const LandingNoReturn& f : fields)
      list.push_back({{"id", f.id}, {"name", f.name}, {"point_of_no_return", pointOfNoReturnJson(f.point)}});
    j["rally_points_of_no_return"] = list;
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    printSummary(j, what);
    std::cout << "  point of no return: " << pointOfNoReturnText(no_return) << "\n";
    for (const LandingNoReturn& f : fields) {
      const std::string field = "rally point " + std::to_string(f.id) + (f.name.empty() ? "" : " (" + f.name + ")");
      std::cout << "  point of no return to " << field << ": " << pointOfNoReturnText(f.point, field) << "\n";
    }
  }
  return outcome.ok() ? kExitOk : kExitFailed;
}

}  // namespace

void addSimulateCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<SimulateArgs>();
  auto* sub = app.add_subcommand(
      "simulate",
      "Predict a flight: the initial route with its faults from take-off, or (--route) a route flown after the "
      "fault is diagnosed. Exit 0 when the flight lands (home, or the rally point --route ends at), 1 when it fails (reasons include geofence), 2 on bad input.");
  sub->add_option("SCENARIO", args->scenario, "scenario file (pdm-scenario JSON)")->required();
  auto* route = sub->add_option("--route", args->route,
                                "waypoints to fly after the fault, ending at home or a rally point (it lands there), e.g. 4,5,8,1");
  sub->add_flag("--initial", args->initial, "fly the scenario's initial route from take-off (the default)")
      ->excludes(route);
  sub->add_option("--csv", args->csv, "write one row per output sample (every dt and at every event) to FILE");
  sub->add_option(
      "--legs", args->legs,
      "write one row per leg (from,to,duration_s,energy_wh,soc_arrival,motor_temp_arrival_c,margin) "
      "to FILE; after the fault with --route");
  sub->add_flag("--json", args->json, "print exactly one JSON object on stdout");
  sub->callback([&ctx, args] { runGuarded(ctx, "simulate", [&] { return run(*args); }); });
}

}  // namespace pdm::cli
