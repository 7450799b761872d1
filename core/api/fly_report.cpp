// SPDX-License-Identifier: GPL-3.0-or-later
#include "api/fly_report.h"

#include "loop/flight_log.h"

namespace pdm::api {
namespace {

Table telemetryTable(const std::vector<TelemetrySample>& t) {
  Table out;
  out.names = {"t_s",
               "x_m",
               "y_m",
               "z_m",
               "airspeed_mps",
               "voltage_v",
               "current_a",
               "motor1_current_a",
               "motor2_current_a",
               "battery_temp_c",
               "motor1_temp_c",
               "motor2_temp_c"};
  out.columns.assign(out.names.size(), std::vector<double>(t.size()));
  for (std::size_t k = 0; k < t.size(); ++k) {
    const TelemetrySample& z = t[k];
    const double row[] = {z.t_s,
                          z.x_m,
                          z.y_m,
                          z.z_m,
                          z.airspeed_mps,
                          z.voltage_v,
                          z.current_a,
                          z.motor1_current_a,
                          z.motor2_current_a,
                          z.battery_temp_c,
                          z.motor1_temp_c,
                          z.motor2_temp_c};
    for (std::size_t c = 0; c < out.names.size(); ++c) out.columns[c][k] = row[c];
  }
  return out;
}

}  // namespace

FlyReport flyReport(const FlightResult& r, double wall_s) {
  FlyReport out;
  out.outcome = std::string(missionOutcomeName(r.outcome));
  out.reward = r.reward;
  out.reward_collected = r.reward_collected;
  out.visited = r.visited;
  out.duration_s = r.duration_s;
  out.seed = r.seed;
  for (const TimedFault& f : r.faults)
    out.faults.push_back({f.motor, f.onset_s, f.efficiency, f.magnitude, f.growth_per_s * 60.0});
  for (const pdm::DetectionRecord& d : r.detections)
    out.detections.push_back({d.t_s, d.motor, d.efficiency_estimate, d.false_alarm});
  out.detection_delay_s = r.detection_delay_s;
  out.false_alarms = r.false_alarms;
  for (const pdm::ReplanRecord& p : r.replans)
    out.replans.push_back({p.t_s, std::string(replanReasonName(p.reason)), p.route, p.planner_wall_s});
  out.soc_rmse = r.soc_rmse;
  out.efficiency_error = r.efficiency_error;
  out.wall_s = wall_s;
  out.telemetry = telemetryTable(r.telemetry);
  out.log = flightLogLines(r.events);
  return out;
}

}  // namespace pdm::api
