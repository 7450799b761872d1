// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON objects of `pdm simulate --json`, `predict --json`, `fly --json` and `battery --json`
// (docs/formats.md), written from the public reports with the keys and key order the command line uses.
#include <nlohmann/json.hpp>

#include "io/prediction_json.h"
#include "pdm/battery.h"
#include "pdm/fly.h"
#include "pdm/predict.h"
#include "pdm/simulate.h"

namespace pdm::api {
namespace {

template <typename J, typename T>
J orNull(const std::optional<T>& v) {
  return v ? J(*v) : J(nullptr);
}

template <typename J>
J noReturnJson(const PointOfNoReturn& p) {
  return pointOfNoReturnJson<J>(p);
}

}  // namespace

std::string toJson(const Flight& f, int indent) {
  using J = nlohmann::json;
  J j;
  j["status"] = f.status;
  j["failure"] = f.failure ? J{{"reason", *f.failure}, {"t_s", f.failure_t_s.value_or(0.0)}} : J(nullptr);
  j["reward"] = f.reward;
  j["visited"] = f.visited;
  j["duration_s"] = f.duration_s;
  j["max_motor_temp_c"] = f.max_motor_temp_c;
  j["soc_end"] = f.soc_end;
  j["energy_index_end"] = f.energy_index_end;
  j["health_index_end"] = f.health_index_end;
  j["margin"] = f.margin;
  J events = J::array();
  for (const FlightEvent& e : f.events) {
    J ev{{"type", e.type}, {"t_s", e.t_s}};
    if (e.type == "failure")
      ev["reason"] = e.reason;
    else
      ev["id"] = e.id;
    events.push_back(ev);
  }
  j["events"] = events;
  j["energy_wh"] = f.energy_wh;
  j["point_of_no_return"] = noReturnJson<J>(f.point_of_no_return);
  j["battery"] = {{"capacity_ah", f.battery.capacity_ah},
                  {"capacity_fraction", f.battery.capacity_fraction},
                  {"resistance_factor", f.battery.resistance_factor},
                  {"cell", f.battery.cell}};
  return j.dump(indent);
}

std::string toJson(const Prediction& p, int indent) {
  using J = nlohmann::ordered_json;
  J j = predictionJson(p, p.method);  // the one writer `pdm predict` uses too
  if (p.point_of_no_return) j["point_of_no_return"] = noReturnJson<J>(*p.point_of_no_return);
  return j.dump(indent);
}

std::string toJson(const FlyReport& r, int indent) {
  using J = nlohmann::json;
  J faults = J::array();
  for (const FaultRecord& f : r.faults)
    faults.push_back({{"motor", f.motor},
                      {"onset_s", f.onset_s},
                      {"efficiency", f.efficiency},
                      {"magnitude", f.magnitude},
                      {"growth_per_min", f.growth_per_min}});
  J detections = J::array();
  for (const DetectionRecord& d : r.detections)
    detections.push_back(
        {{"t_s", d.t_s}, {"motor", d.motor}, {"efficiency_estimate", d.efficiency_estimate}});
  J replans = J::array();
  for (const ReplanRecord& p : r.replans)
    replans.push_back(
        {{"t_s", p.t_s}, {"reason", p.reason}, {"route", p.route}, {"planner_wall_s", p.planner_wall_s}});
  J j;
  j["outcome"] = r.outcome;
  j["reward"] = r.reward;
  j["reward_collected"] = r.reward_collected;
  j["visited"] = r.visited;
  j["duration_s"] = r.duration_s;
  j["seed"] = r.seed;
  j["faults"] = faults;
  j["detections"] = detections;
  j["detection_delay_s"] = orNull<J>(r.detection_delay_s);
  j["false_alarms"] = r.false_alarms;
  j["replans"] = replans;
  j["soc_rmse"] = r.soc_rmse;
  j["efficiency_error"] = orNull<J>(r.efficiency_error);
  j["wall_s"] = r.wall_s;
  return j.dump(indent);
}

std::string toJson(const BatteryReport& r, int indent) {
  using J = nlohmann::ordered_json;
  if (r.samples == 0) return J{{"eod_s", orNull<J>(r.eod_s)}}.dump(indent);
  J j;
  j["eod_s"] = r.eod_summary ? J{{"mean", r.eod_summary->mean}, {"p5", r.eod_summary->p5},
                                 {"p25", r.eod_summary->p25},   {"p50", r.eod_summary->p50},
                                 {"p75", r.eod_summary->p75},   {"p95", r.eod_summary->p95}}
                             : J(nullptr);
  j["samples"] = r.samples;
  j["seed"] = r.seed;
  j["not_reached"] = r.not_reached;
  return j.dump(indent);
}

}  // namespace pdm::api
