// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/kinematic_settings_io.h"

#include "io/json_pretty_writer.h"
#include "io/scenario_rules.h"
#include "mission/point_distance.h"

namespace pdm {
namespace {

namespace rules = scenario_rules;
constexpr Presence kOpt = Presence::Optional;
constexpr DistanceKind kNamedKinds[] = {DistanceKind::Euclidean, DistanceKind::Euc2d, DistanceKind::Ceil2d,
                                        DistanceKind::Att, DistanceKind::Geo};

std::string namedKinds() {
  std::string out;
  for (DistanceKind k : kNamedKinds)
    out += (out.empty() ? "\"" : ", \"") + std::string(distanceKindName(k)) + "\"";
  return out;
}

// {"matrix": [[...], ...]}: n rows of n finite lengths >= 0 (the diagonal is not used).
void readMatrix(JsonObjectReader& distance, std::size_t n, KinematicSettings& k) {
  auto& issues = distance.issues();
  const auto* rows = distance.array("matrix", Presence::Required);
  distance.finish();
  if (!rows) return;
  const std::string path = distance.pathOf("matrix");
  if (rows->size() != n) {
    issues.add(path, "must have one row per waypoint (" + std::to_string(n) + "), found " +
                         std::to_string(rows->size()));
    return;
  }
  k.distance = DistanceKind::Matrix;
  k.matrix.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& row = (*rows)[i];
    const std::string row_path = jsonPointerChild(path, i);
    if (!expectArray(row, row_path, issues)) continue;
    if (row.size() != n) {
      issues.add(row_path,
                 "must hold " + std::to_string(n) + " lengths, found " + std::to_string(row.size()));
      continue;
    }
    for (std::size_t j = 0; j < n; ++j)
      if (auto v = readNumber(row[j], jsonPointerChild(row_path, j), issues, rules::kDistance_m))
        k.matrix[i * n + j] = *v;
  }
}

void readDistance(JsonObjectReader& planning, std::size_t n, KinematicSettings& k) {
  auto& issues = planning.issues();
  const auto* v = planning.find("distance", kOpt);
  if (!v) return;
  const std::string path = planning.pathOf("distance");
  if (v->is_string()) {
    const std::string name = v->get<std::string>();
    for (DistanceKind kind : kNamedKinds)
      if (name == distanceKindName(kind)) {
        k.distance = kind;
        return;
      }
    issues.add(path, "unknown distance \"" + name + "\" (known: " + namedKinds() + ", or {\"matrix\": ...})");
    return;
  }
  if (v->is_object()) {
    JsonObjectReader distance(*v, path, issues);
    readMatrix(distance, n, k);
    return;
  }
  issues.add(path, std::string("must be one of ") + namedKinds() + " or {\"matrix\": [[...], ...]} (found " +
                       v->type_name() + ")");
}

}  // namespace

void readKinematicPlanning(JsonObjectReader& planning, Scenario& s) {
  auto& issues = planning.issues();
  if (!s.kinematic) {
    for (const char* key : {"distance", "budget", "end_id"})
      if (planning.find(key, kOpt))
        issues.add(planning.pathOf(key), "only with the kinematic vehicle (\"vehicle\": \"kinematic\")");
    return;
  }
  KinematicSettings& k = *s.kinematic;
  readDistance(planning, s.waypoints.size(), k);
  if (auto b = planning.number("budget", Presence::Required, rules::kBudget)) k.budget = *b;
  if (auto e = planning.integer("end_id", kOpt, rules::kId)) k.end_id = static_cast<int>(*e);
}

void checkKinematicScenario(JsonObjectReader& root, const nlohmann::json& j, const Scenario& s) {
  if (!s.kinematic) return;
  scenario_rules::KinematicBlocks present;
  present.planning = j.contains("planning");
  present.uncertainty = j.contains("uncertainty");
  present.environment = j.contains("environment");
  present.sensors = j.contains("sensors");
  present.dm = j.contains("dm");
  present.truth = j.contains("truth");
  present.battery_health = j.contains("battery_health");
  present.geofence = j.contains("geofence");
  present.rally_points = j.contains("rally_points");
  scenario_rules::checkKinematic(s, present, root.issues());
}

void addKinematicPlanningJson(const KinematicSettings& k, std::size_t n, nlohmann::ordered_json& planning) {
  using J = nlohmann::ordered_json;
  if (k.distance == DistanceKind::Matrix) {
    J rows = J::array();
    for (std::size_t i = 0; i < n; ++i) {
      J row = J::array();
      for (std::size_t c = 0; c < n; ++c) row.push_back(jsonNumber(k.matrix[i * n + c]));
      rows.push_back(std::move(row));
    }
    planning["distance"] = {{"matrix", std::move(rows)}};
  } else {
    planning["distance"] = std::string(distanceKindName(k.distance));
  }
  planning["budget"] = jsonNumber(k.budget);
  planning["end_id"] = k.end_id;
}

}  // namespace pdm
