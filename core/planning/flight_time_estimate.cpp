// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/flight_time_estimate.h"

#include <algorithm>
#include <cmath>

namespace pdm {
namespace {

constexpr double kMinAirspeed = 1.0;  // m/s, guards a zero in the table

struct Point {
  double x, y, z;
};

}  // namespace

FlightTimeEstimate::FlightTimeEstimate(const ReplanningProblem& problem)
    : FlightTimeEstimate(table(problem), problem.terminals.front()) {}

LegCostMatrix FlightTimeEstimate::table(const ReplanningProblem& problem) {
  const auto& wps = problem.scenario.waypoints;
  const std::size_t rows = wps.size() + 1;
  std::vector<Point> at{{problem.start.x_m, problem.start.y_m, problem.start.z_m}};
  std::vector<int> ids;
  for (const Waypoint& w : wps) {
    ids.push_back(w.id);
    at.push_back({w.x_m, w.y_m, w.z_m});
  }
  std::vector<double> time_s(rows * rows, 0.0);
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 1; j < rows; ++j) {
      const double d = std::hypot(at[j].x - at[i].x, at[j].y - at[i].y, at[j].z - at[i].z);
      time_s[i * rows + j] = d / std::max(kMinAirspeed, wps[j - 1].airspeed_mps);
    }
  }
  return LegCostMatrix(ids, std::move(time_s));
}

double FlightTimeEstimate::routeTime(const std::vector<int>& body) const {
  double t = 0.0;
  int from = kStartId;
  for (int id : body) {
    t += legTime(from, id);
    from = id;
  }
  return t + legTime(from, end_);
}

}  // namespace pdm
