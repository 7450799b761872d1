// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/flight_time_estimate.h"

#include <algorithm>
#include <cmath>

namespace pdm {
namespace {

constexpr double kMinAirspeed = 1.0;  // m/s, guards a zero in the table
constexpr std::size_t kNoSlot = static_cast<std::size_t>(-1);

struct Point {
  double x, y, z;
};

}  // namespace

FlightTimeEstimate::FlightTimeEstimate(const ReplanningProblem& problem) : home_(problem.home_id) {
  const auto& wps = problem.scenario.waypoints;
  rows_ = wps.size() + 1;
  std::vector<Point> at{{problem.start.x_m, problem.start.y_m, problem.start.z_m}};
  slot_[kStartId] = 0;
  for (std::size_t i = 0; i < wps.size(); ++i) {
    slot_[wps[i].id] = i + 1;
    at.push_back({wps[i].x_m, wps[i].y_m, wps[i].z_m});
  }
  time_s_.assign(rows_ * rows_, 0.0);
  for (std::size_t i = 0; i < rows_; ++i) {
    for (std::size_t j = 1; j < rows_; ++j) {
      const double d = std::hypot(at[j].x - at[i].x, at[j].y - at[i].y, at[j].z - at[i].z);
      time_s_[i * rows_ + j] = d / std::max(kMinAirspeed, wps[j - 1].airspeed_mps);
    }
  }
}

std::size_t FlightTimeEstimate::slot(int id) const {
  const auto it = slot_.find(id);
  return it == slot_.end() ? kNoSlot : it->second;
}

double FlightTimeEstimate::legTime(int from, int to) const {
  const std::size_t a = slot(from), b = slot(to);
  if (a == kNoSlot || b == kNoSlot) return 0.0;
  return time_s_[a * rows_ + b];
}

double FlightTimeEstimate::routeTime(const std::vector<int>& body) const {
  double t = 0.0;
  int from = kStartId;
  for (int id : body) {
    t += legTime(from, id);
    from = id;
  }
  return t + legTime(from, home_);
}

}  // namespace pdm
