// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/route_local_search.h"
#include "planning/unvisited_candidates.h"

#include <algorithm>

namespace pdm {
namespace {

// A reordering must free this share of the budget to count: smaller gains are integration noise and would
// let the climb wander between near-equal orders.
constexpr double kMarginStep = 1e-3;
constexpr double kRewardEps = 1e-9;
constexpr int kMaxSegment = 3;           // or-opt moves segments of 1..3 waypoints
constexpr std::size_t kPlacesTried = 2;  // insertion places flown per waypoint, cheapest detour first
// The flight-time estimate ignores heating and climbs: a detour predicted to overdraw the margin by up to
// this share of the budget is still flown.
constexpr double kMarginSlack = 0.1;
constexpr int kStartId = FlightTimeEstimate::kStartId;

}  // namespace

RouteLocalSearch::RouteLocalSearch(RouteArchive& archive, const ReplanningProblem& problem,
                                   const FlightTimeEstimate& times, ChildBound bound)
    : archive_(archive), problem_(problem), times_(times), bound_(std::move(bound)) {}

double RouteLocalSearch::reward(int id) const {
  const Waypoint* w = problem_.scenario.findWaypoint(id);
  return w ? w->reward : 0.0;
}

std::vector<int> RouteLocalSearch::unvisited(const std::vector<int>& body) const {
  std::vector<int> open = unvisitedCandidates(problem_.candidates, body);
  std::stable_sort(open.begin(), open.end(), [&](int a, int b) { return reward(a) > reward(b); });
  return open;
}

bool RouteLocalSearch::affordable(const Current& cur, double extra_s) const {
  const double rate = std::max(0.0, 1.0 - cur.margin) / std::max(cur.time_s, 1.0);  // margin per second
  return cur.margin - extra_s * rate >= -kMarginSlack;
}

std::vector<std::pair<std::size_t, double>> RouteLocalSearch::insertionPlaces(const std::vector<int>& body,
                                                                              int id) const {
  std::vector<std::pair<std::size_t, double>> places;
  for (std::size_t pos = 0; pos <= body.size(); ++pos) {
    const int prev = pos == 0 ? kStartId : body[pos - 1];
    const int next = pos == body.size() ? problem_.home_id : body[pos];
    places.emplace_back(pos,
                        times_.legTime(prev, id) + times_.legTime(id, next) - times_.legTime(prev, next));
  }
  std::stable_sort(places.begin(), places.end(),
                   [](const auto& a, const auto& b) { return a.second < b.second; });
  if (places.size() > kPlacesTried) places.resize(kPlacesTried);
  return places;
}

std::vector<int> RouteLocalSearch::improve(const std::vector<int>& route) {
  stopped_ = false;
  const Evaluation* e = archive_.evaluate(route);
  if (!e) {
    stopped_ = true;
    return route;
  }
  if (!e->feasible || route.empty()) return route;
  Current cur;
  cur.body.assign(route.begin(), route.end() - 1);
  cur.end = route.back();
  cur.reward = e->reward;
  cur.margin = archive_.margin(*e);
  cur.time_s = times_.routeTime(cur.body);
  while (!stopped_) {
    if (insertMove(cur) || replaceMove(cur)) continue;
    if (stopped_ || !reorderMove(cur)) break;
  }
  cur.body.push_back(cur.end);
  return cur.body;
}

bool RouteLocalSearch::tryMove(Current& cur, const std::vector<int>& body, bool same_reward) {
  // The bound where the new route leaves the current one: if nothing through it can match the current
  // reward, the move cannot help (its prefix is the current route's, so this flies no leg).
  if (bound_) {
    std::size_t q = 0;
    while (q < body.size() && q < cur.body.size() && body[q] == cur.body[q]) ++q;
    if (q < body.size()) {
      const std::vector<int> prefix(body.begin(), body.begin() + static_cast<long>(q));
      const double b = bound_(prefix, body[q]);
      if (same_reward ? b < cur.reward - kRewardEps : b <= cur.reward + kRewardEps) return false;
    }
  }
  // The forward legs first: a failing one rules the route out without a simulator call.
  Evaluation forward;
  if (!archive_.evaluatePrefix(body, forward)) {
    stopped_ = true;
    return false;
  }
  if (!forward.feasible) return false;
  std::vector<int> route;
  const Evaluation* e = archive_.evaluateCompletions(body, &route);
  if (!e) {
    stopped_ = true;
    return false;
  }
  if (!e->feasible) return false;
  const double m = archive_.margin(*e);
  const bool better = same_reward ? (e->reward >= cur.reward - kRewardEps && m > cur.margin + kMarginStep)
                                  : e->reward > cur.reward + kRewardEps;
  if (!better) return false;
  cur.body = body;
  cur.end = route.back();
  cur.reward = e->reward;
  cur.margin = m;
  cur.time_s = times_.routeTime(body);
  ++accepted_;
  return true;
}

bool RouteLocalSearch::insertMove(Current& cur) {
  for (int u : unvisited(cur.body)) {  // most rewarding first
    for (const auto& [pos, extra_s] : insertionPlaces(cur.body, u)) {
      if (!affordable(cur, extra_s)) continue;
      std::vector<int> body = cur.body;
      body.insert(body.begin() + static_cast<long>(pos), u);
      if (tryMove(cur, body, false)) return true;
      if (stopped_) return false;
    }
  }
  return false;
}

bool RouteLocalSearch::replaceMove(Current& cur) {
  // Remove one waypoint and insert a more rewarding one anywhere; largest gain first.
  struct Swap {
    std::size_t pos;
    int u;
    double gain;
  };
  std::vector<Swap> swaps;
  const std::vector<int> open = unvisited(cur.body);
  for (std::size_t pos = 0; pos < cur.body.size(); ++pos)
    for (int u : open)
      if (reward(u) > reward(cur.body[pos])) swaps.push_back({pos, u, reward(u) - reward(cur.body[pos])});
  std::stable_sort(swaps.begin(), swaps.end(), [](const Swap& a, const Swap& b) { return a.gain > b.gain; });
  for (const Swap& s : swaps) {
    std::vector<int> reduced = cur.body;
    reduced.erase(reduced.begin() + static_cast<long>(s.pos));
    const double saved_s = cur.time_s - times_.routeTime(reduced);  // cur.time_s = routeTime(cur.body)
    for (const auto& [pos, extra_s] : insertionPlaces(reduced, s.u)) {
      if (!affordable(cur, extra_s - saved_s)) continue;
      std::vector<int> body = reduced;
      body.insert(body.begin() + static_cast<long>(pos), s.u);
      if (tryMove(cur, body, false)) return true;
      if (stopped_) return false;
    }
  }
  return false;
}

bool RouteLocalSearch::reorderMove(Current& cur) {
  // Every or-opt (a segment of 1..3 moved), swap and 2-opt (a stretch reversed) of the route; only those the
  // estimate finds shorter are flown, shortest first.
  const std::size_t n = cur.body.size();
  std::vector<std::pair<double, std::vector<int>>> moves;
  auto consider = [&](std::vector<int> body) {
    const double t = times_.routeTime(body);
    if (t < cur.time_s - 1e-9) moves.emplace_back(t, std::move(body));
  };
  for (std::size_t len = 1; len <= static_cast<std::size_t>(kMaxSegment) && len < n; ++len) {
    for (std::size_t from = 0; from + len <= n; ++from) {
      std::vector<int> rest = cur.body;
      const std::vector<int> seg(rest.begin() + static_cast<long>(from),
                                 rest.begin() + static_cast<long>(from + len));
      rest.erase(rest.begin() + static_cast<long>(from), rest.begin() + static_cast<long>(from + len));
      for (std::size_t to = 0; to <= rest.size(); ++to) {
        if (to == from) continue;
        std::vector<int> body = rest;
        body.insert(body.begin() + static_cast<long>(to), seg.begin(), seg.end());
        consider(std::move(body));
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {  // adjacent swaps are or-opt moves already
      std::vector<int> swapped = cur.body;
      std::swap(swapped[i], swapped[j]);
      consider(std::move(swapped));
      if (j - i < 3) continue;  // reversing three is a swap
      std::vector<int> reversed = cur.body;
      std::reverse(reversed.begin() + static_cast<long>(i), reversed.begin() + static_cast<long>(j + 1));
      consider(std::move(reversed));
    }
  }
  std::stable_sort(moves.begin(), moves.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& move : moves) {
    if (tryMove(cur, move.second, true)) return true;
    if (stopped_) return false;
  }
  return false;
}

}  // namespace pdm
