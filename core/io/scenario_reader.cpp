// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/scenario_reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "io/bundled_vehicles.h"
#include "io/fence_blocks_reader.h"
#include "io/file_header.h"
#include "io/json_object_reader.h"
#include "io/kinematic_settings_io.h"
#include "io/mission_blocks_reader.h"
#include "io/scenario_rules.h"
#include "io/vehicle_io.h"
#include "io/waypoint_limits.h"
#include "model/atmosphere.h"

namespace pdm {
namespace {

namespace rules = scenario_rules;
constexpr Presence kReq = Presence::Required;
constexpr Presence kOpt = Presence::Optional;

bool looksLikePath(const std::string& ref) {
  return ref.find('/') != std::string::npos ||
         (ref.size() >= 5 && ref.compare(ref.size() - 5, 5, ".json") == 0);
}

// Fills s.vehicle and s.vehicle_ref; returns whether the vehicle is usable for the waypoint checks.
bool readVehicle(JsonObjectReader& root, const std::filesystem::path& base_dir, Scenario& s) {
  auto& issues = root.issues();
  const auto* v = root.find("vehicle", kReq);
  if (!v) return false;
  const std::string path = root.pathOf("vehicle");
  // The kinematic rung: a point with no physical parameters
  // (docs/formats.md#the-kinematic-vehicle-and-the-orienteering-literatures-files). Not "usable" for the
  // waypoints' airspeed checks, which concern an aircraft.
  const bool kinematic_object =
      v->is_object() && v->size() == 1 && v->contains("model") && (*v)["model"] == kKinematicVehicleName;
  if ((v->is_string() && *v == kKinematicVehicleName) || kinematic_object) {
    s.vehicle_ref = kKinematicVehicleName;
    s.kinematic = KinematicSettings{};
    return false;
  }
  if (v->is_object()) {
    auto r = parseVehicleJson(*v, path, base_dir);
    issues.append(r.issues);
    if (!r.vehicle) return false;
    s.vehicle = std::move(*r.vehicle);
    s.vehicle_ref.clear();
    return true;
  }
  if (!v->is_string()) {
    issues.add(path, std::string("must be a bundled vehicle name, a path or an object (found ") +
                         v->type_name() + ")");
    return false;
  }
  const auto ref = v->get<std::string>();
  if (ref.empty()) {
    issues.add(path, "must not be empty");
    return false;
  }
  s.vehicle_ref = ref;
  if (looksLikePath(ref)) {
    auto r = loadVehicleFile(base_dir / ref);
    for (const auto& i : r.issues) issues.add(path, ref + ": " + i.toString());
    if (!r.vehicle) return false;
    s.vehicle = std::move(*r.vehicle);
    return true;
  }
  const auto names = bundledVehicleNames();
  if (std::find(names.begin(), names.end(), ref) != names.end()) {
    auto r = loadBundledVehicle(ref);
    for (const auto& i : r.issues) issues.add(path, "bundled " + ref + ": " + i.toString());
    if (!r.vehicle) return false;
    s.vehicle = std::move(*r.vehicle);
    return true;
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  issues.add(path, "unknown vehicle \"" + ref + "\" (bundled vehicles: " + list +
                       "; a path must contain '/' or end in .json)");
  return false;
}

void readHome(JsonObjectReader& root, GeoHome& home) {
  auto h = root.object("home", kOpt);
  if (!h) return;
  if (auto x = h->number("lat_deg", kReq, rules::kHomeLat_deg)) home.lat_deg = *x;
  if (auto x = h->number("lon_deg", kReq, rules::kHomeLon_deg)) home.lon_deg = *x;
  if (auto x = h->number("alt_amsl_m", kReq, rules::kHomeAlt_m)) home.alt_amsl_m = *x;
  h->finish();
}

struct WaypointIds {
  std::set<int> ids;
  bool complete = false;  // every waypoint has a valid id, so a route id outside `ids` is undefined
};

WaypointIds readWaypoints(JsonObjectReader& root, bool vehicle_ok, Scenario& s) {
  auto& issues = root.issues();
  WaypointIds result;
  auto& ids = result.ids;
  const auto* list = root.array("waypoints", kReq);
  if (!list) return result;
  result.complete = true;
  const std::string list_path = root.pathOf("waypoints");
  if (list->empty()) issues.add(list_path, "must not be empty");
  std::map<int, std::size_t> first_index;
  for (std::size_t i = 0; i < list->size(); ++i) {
    JsonObjectReader r((*list)[i], jsonPointerChild(list_path, i), issues);
    if (!r.isObject()) {
      result.complete = false;
      continue;
    }
    Waypoint w;
    w.airspeed_mps = s.vehicle.default_airspeed_mps;
    w.bank_deg = s.vehicle.default_bank_deg;
    if (auto id = r.integer("id", kReq, rules::kId)) {
      w.id = static_cast<int>(*id);
      if (auto [it, fresh] = first_index.emplace(w.id, i); !fresh)
        issues.add(r.pathOf("id"), rules::duplicateId(w.id, jsonPointerChild(list_path, it->second)));
      ids.insert(w.id);
    } else {
      result.complete = false;
    }
    if (auto name = r.string("name", kOpt)) w.name = *name;
    const auto x = r.number("x_m", kReq, kWaypointXYRange_m);
    const auto y = r.number("y_m", kReq, kWaypointXYRange_m);
    const auto z = r.number("z_m", kReq, kWaypointZRange_m);
    if (x) w.x_m = *x;
    if (y) w.y_m = *y;
    if (z) w.z_m = *z;
    if (auto reward = r.number("reward", kReq, kWaypointRewardRange)) w.reward = *reward;
    const bool airspeed_given = r.has("airspeed_mps");
    const auto airspeed = r.number("airspeed_mps", kOpt, kWaypointAirspeedRange_mps);
    if (airspeed) w.airspeed_mps = *airspeed;
    if (auto bank = r.number("bank_deg", kOpt, kWaypointBankRange_deg)) w.bank_deg = *bank;
    if (vehicle_ok && z && (airspeed || !airspeed_given))
      rules::checkAirspeed(w, airspeed_given, s.vehicle, s.home.alt_amsl_m, r.pathOf("airspeed_mps"), issues);
    r.finish();
    s.waypoints.push_back(std::move(w));
  }
  if (!list->empty() && !first_index.empty() && !first_index.count(1))
    issues.add(list_path, rules::kMustContainHome);
  return result;
}

// Returns whether the route is fully valid (so that fault legs can be checked against it).
bool readRoute(JsonObjectReader& root, const WaypointIds& defined, Scenario& s) {
  auto& issues = root.issues();
  const auto* list = root.array("initial_route", kReq);
  if (!list) return false;
  const std::string path = root.pathOf("initial_route");
  const std::size_t before = issues.size();
  for (std::size_t i = 0; i < list->size(); ++i) {
    const auto id = readInteger((*list)[i], jsonPointerChild(path, i), issues, rules::kId);
    if (!id) continue;
    if (defined.complete && !defined.ids.count(static_cast<int>(*id)))
      issues.add(jsonPointerChild(path, i), rules::undefinedWaypoint(*id));
    s.initial_route.push_back(static_cast<int>(*id));
  }
  if (list->size() < 2) {
    issues.add(path, rules::kRouteTooShort);
  } else {
    const auto& first = (*list)[0];
    const auto& last = list->back();
    if (first.is_number_integer() && first != 1)
      issues.add(jsonPointerChild(path, std::size_t{0}), rules::kRouteStartsAtHome);
    // A kinematic route ends at planning.end_id, checked once that is read (rules::checkKinematic).
    if (last.is_number_integer() && last != 1 && !s.kinematic)
      issues.add(jsonPointerChild(path, list->size() - 1), rules::kRouteEndsAtHome);
  }
  return issues.size() == before;
}

void readOnset(JsonObjectReader& onset, const std::set<std::pair<int, int>>* legs, FaultOnset& o) {
  auto& issues = onset.issues();
  const bool by_leg = onset.has("leg") || onset.has("fraction");
  const bool by_time = onset.has("time_s");
  if (by_leg && by_time) {
    issues.add(onset.path(), "give either \"leg\" and \"fraction\" or \"time_s\", not both");
    onset.find("leg", kOpt);
    onset.find("fraction", kOpt);
    onset.find("time_s", kOpt);
  } else if (by_leg) {
    o.kind = FaultOnset::Kind::Leg;
    if (const auto* leg = onset.array("leg", kReq)) {
      const std::string path = onset.pathOf("leg");
      if (leg->size() != 2) {
        issues.add(path, rules::kLegNotPair);
      } else {
        const auto a = readInteger((*leg)[0], jsonPointerChild(path, std::size_t{0}), issues, rules::kId);
        const auto b = readInteger((*leg)[1], jsonPointerChild(path, std::size_t{1}), issues, rules::kId);
        if (a && b) {
          o.leg_from = static_cast<int>(*a);
          o.leg_to = static_cast<int>(*b);
          if (legs && !legs->count({o.leg_from, o.leg_to})) issues.add(path, rules::notALeg(*a, *b));
        }
      }
    }
    if (auto f = onset.number("fraction", kReq, rules::kOnsetFraction)) o.fraction = *f;
  } else if (by_time) {
    o.kind = FaultOnset::Kind::Time;
    if (auto t = onset.number("time_s", kReq, rules::kOnsetTime_s)) o.time_s = *t;
  } else {
    issues.add(onset.path(), "must give either \"leg\" and \"fraction\" or \"time_s\"");
  }
  onset.finish();
}

void readFaults(JsonObjectReader& root, bool route_ok, bool vehicle_ok, Scenario& s) {
  auto& issues = root.issues();
  const auto* list = root.array("faults", kOpt);
  if (!list) return;
  std::set<std::pair<int, int>> legs;
  for (std::size_t i = 1; i < s.initial_route.size(); ++i)
    legs.emplace(s.initial_route[i - 1], s.initial_route[i]);
  const std::string list_path = root.pathOf("faults");
  for (std::size_t i = 0; i < list->size(); ++i) {
    JsonObjectReader r((*list)[i], jsonPointerChild(list_path, i), issues);
    if (!r.isObject()) continue;
    const auto type = r.string("type", kReq);
    if (type && *type != "motor_failure") {
      issues.add(r.pathOf("type"), "unknown fault type \"" + *type + "\" (known: motor_failure)");
      continue;
    }
    MotorFault f;
    if (auto m = r.integer("motor", kReq, rules::kMotor)) f.motor = static_cast<int>(*m);
    const double eta_nominal = vehicle_ok ? s.vehicle.eta_m_nominal : 1.0;
    if (auto e = r.number("efficiency", kReq, rules::kFaultEfficiency)) {
      if (*e > eta_nominal)
        issues.add(r.pathOf("efficiency"), rules::efficiencyAboveNominal(eta_nominal));
      else
        f.efficiency = *e;
    }
    if (auto m = r.number("magnitude", kOpt, rules::kFaultMagnitude)) f.magnitude = *m;
    if (auto g = r.number("growth_per_min", kOpt, rules::kFaultGrowth_per_min)) f.growth_per_min = *g;
    if (auto onset = r.object("onset", kReq)) readOnset(*onset, route_ok ? &legs : nullptr, f.onset);
    r.finish();
    s.faults.push_back(f);
  }
}

void readSimulation(JsonObjectReader& root, SimulationSettings& sim) {
  auto r = root.object("simulation", kOpt);
  if (!r) return;
  if (auto mode = r->string("mode", kOpt)) {
    if (auto known = simulationModeFromName(*mode))
      sim.mode = *known;
    else
      r->issues().add(r->pathOf("mode"),
                      "must be \"deterministic\" or \"stochastic\" (found \"" + *mode + "\")");
  }
  if (auto dt = r->number("dt_s", kOpt, rules::kDt_s)) sim.dt_s = *dt;
  if (auto tol = r->object("tolerance_m", kOpt)) {
    if (auto x = tol->number("x", kOpt, rules::kTolerance_m)) sim.tolerance_x_m = *x;
    if (auto y = tol->number("y", kOpt, rules::kTolerance_m)) sim.tolerance_y_m = *y;
    if (auto z = tol->number("z", kOpt, rules::kTolerance_m)) sim.tolerance_z_m = *z;
    tol->finish();
  }
  if (auto seed = r->unsignedInteger("seed", kOpt)) sim.seed = *seed;
  r->finish();
}

// docs/battery.md: the pack's health, both factors required when the block is given.
void readBatteryHealth(JsonObjectReader& root, Scenario& s) {
  auto r = root.object("battery_health", kOpt);
  if (!r) return;
  BatteryHealth h;
  if (auto f = r->number("capacity_fraction", kReq, rules::kCapacityFraction)) h.capacity_fraction = *f;
  if (auto f = r->number("resistance_factor", kReq, rules::kResistanceFactor)) h.resistance_factor = *f;
  r->finish();
  s.battery_health = h;
}

void readPlanning(JsonObjectReader& root, Scenario& s) {
  Objective& objective = s.objective;
  auto r = root.object("planning", kOpt);
  if (!r) return;
  if (auto o = r->object("objective", kOpt)) {
    if (auto x = o->number("reward", kOpt, rules::kObjectiveWeight)) objective.reward = *x;
    if (auto x = o->number("health_cost", kOpt, rules::kObjectiveWeight)) objective.health_cost = *x;
    if (auto x = o->number("energy_cost", kOpt, rules::kObjectiveWeight)) objective.energy_cost = *x;
    o->finish();
  }
  readKinematicPlanning(*r, s);
  r->finish();
}

}  // namespace

double levelStallSpeed_mps(const VehicleParams& vehicle, double altitude_amsl_m) {
  const double rho = isaAtmosphere(altitude_amsl_m).density_kgpm3;
  return std::sqrt(2.0 * vehicle.mass_kg * kGravity_mps2 / (rho * vehicle.wing_area_m2 * vehicle.cl_max));
}

ScenarioLoadResult parseScenarioJson(const nlohmann::json& j, const std::filesystem::path& base_dir) {
  IssueList issues;
  Scenario s;
  JsonObjectReader root(j, "", issues);
  if (root.isObject() && readFileHeader(root, "pdm-scenario", kScenarioFormatVersion, kReq)) {
    if (auto name = root.string("name", kOpt)) s.name = *name;
    const bool vehicle_ok = readVehicle(root, base_dir, s);
    readHome(root, s.home);
    const auto ids = readWaypoints(root, vehicle_ok, s);
    const bool route_ok = readRoute(root, ids, s);
    readFaults(root, route_ok, vehicle_ok, s);
    readSimulation(root, s.simulation);
    readPlanning(root, s);
    readBatteryHealth(root, s);
    readEnvironment(root, s);
    readUncertainty(root, s);
    readSensors(root, s);
    readDm(root, s);
    readTruth(root, s);
    readGeofence(root, s);
    readRallyPoints(root, ids.ids, s);
    checkKinematicScenario(root, j, s);
    for (const auto& [key, value] : root.finish()) s.extensions[key] = value->dump();
  }
  ScenarioLoadResult r;
  r.issues = issues.take();
  if (r.issues.empty()) r.scenario = std::move(s);
  return r;
}

}  // namespace pdm
