// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/flight_time_estimate.h"

#include <algorithm>
#include <cmath>

namespace pdm {
namespace {

constexpr double kMinAirspeed = 1.0;   // m/s, guards a zero in the table
constexpr double kMinDetour = 1.0;     // s, so that a free insertion has a finite reward rate
constexpr std::size_t kNoSlot = static_cast<std::size_t>(-1);

struct Point {
  double x, y, z;
};

}  // namespace

FlightTimeEstimate::FlightTimeEstimate(const ReplanningProblem& problem) : home_(problem.home_id) {
  const auto& wps = problem.scenario.waypoints;
  rows_ = wps.size() + 1;
  std::vector<Point> at{{problem.start.x_m, problem.start.y_m, problem.start.z_m}};
  reward_.push_back(0.0);
  slot_[kStartId] = 0;
  for (std::size_t i = 0; i < wps.size(); ++i) {
    slot_[wps[i].id] = i + 1;
    at.push_back({wps[i].x_m, wps[i].y_m, wps[i].z_m});
    reward_.push_back(wps[i].reward);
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

double FlightTimeEstimate::greedyReward(int from, const std::vector<int>& open, double budget_s) const {
  const std::size_t first = slot(from), home = slot(home_);
  if (first == kNoSlot || home == kNoSlot) return 0.0;
  std::vector<std::size_t> path{first, home};
  double used_s = time_s_[first * rows_ + home];
  std::vector<std::size_t> pool;
  for (int id : open)
    if (const std::size_t s = slot(id); s != kNoSlot) pool.push_back(s);
  double gained = 0.0;
  while (!pool.empty()) {
    double best_rate = -1.0, best_detour = 0.0;
    std::size_t best_item = 0, best_pos = 0;
    for (std::size_t k = 0; k < pool.size(); ++k) {
      const std::size_t u = pool[k];
      for (std::size_t pos = 0; pos + 1 < path.size(); ++pos) {
        const std::size_t a = path[pos], b = path[pos + 1];
        const double detour = time_s_[a * rows_ + u] + time_s_[u * rows_ + b] - time_s_[a * rows_ + b];
        if (used_s + detour > budget_s) continue;
        const double rate = reward_[u] / std::max(kMinDetour, detour);
        if (rate > best_rate) {
          best_rate = rate;
          best_detour = detour;
          best_item = k;
          best_pos = pos + 1;
        }
      }
    }
    if (best_rate < 0.0) break;
    path.insert(path.begin() + static_cast<long>(best_pos), pool[best_item]);
    used_s += best_detour;
    gained += reward_[pool[best_item]];
    pool.erase(pool.begin() + static_cast<long>(best_item));
  }
  return gained;
}

}  // namespace pdm
