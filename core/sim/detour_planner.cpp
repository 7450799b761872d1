// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/detour_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "model/atmosphere.h"
#include "sim/last_straight.h"
#include "sim/leg_planner.h"
#include "sim/track_fence_check.h"

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Clearance of the detour corners beyond the margin on the first try; later tries add half a turn radius.
constexpr double kCornerClearance_m = 5.0;
constexpr int kTries = 3;
// Paths tried per clearance (the shortest first), and how many detour points a path may have.
constexpr std::size_t kPathsPerTry = 8;
constexpr std::size_t kMaxVias = 6;
constexpr long kSearchBudget = 20000;
constexpr int kCircleSides = 12;

Vec2 add(Vec2 a, Vec2 b, double k = 1.0) {
  return {a.x + k * b.x, a.y + k * b.y};
}
Vec2 unit(Vec2 v) {
  const double n = std::hypot(v.x, v.y);
  return n > 0.0 ? Vec2{v.x / n, v.y / n} : Vec2{0.0, 0.0};
}

// A corner pushed out along the bisector of its edges' normals n1, n2 (unit): the miter point where it is
// not too sharp, else two points either side of the bisector, each at least `o` from the corner.
void pushCorner(Vec2 v, Vec2 n1, Vec2 n2, double o, std::vector<Vec2>& out) {
  const double c = 1.0 + n1.x * n2.x + n1.y * n2.y;  // 1 + cos(angle between the normals)
  if (c > 0.5) {
    out.push_back(add(v, {n1.x + n2.x, n1.y + n2.y}, o / c));
    return;
  }
  const Vec2 m = unit(add(n1, n2));
  out.push_back(add(v, unit(add(n1, m)), o * std::numbers::sqrt2));
  out.push_back(add(v, unit(add(n2, m)), o * std::numbers::sqrt2));
}

// The kPathsPerTry shortest simple paths from node 0 to node 1 of a visibility graph, shortest first: a
// depth-first branch and bound over the lengths, cut at `limit` and, once that many are found, at the
// longest of them (a path that cannot beat it cannot be among the shortest), so the answer is that of an
// exhaustive search while the search stays within kSearchBudget on the 12-gons of circles.
class PathSearch {
 public:
  PathSearch(const std::vector<Vec2>& nodes, const std::vector<std::vector<bool>>& sees, double limit)
      : sees_(sees), limit_(limit), used_(nodes.size(), false) {
    const std::size_t n = nodes.size();
    dist_.assign(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) dist_[i][j] = dist_[j][i] = distance(nodes[i], nodes[j]);
  }
  std::vector<std::vector<std::size_t>> run() {
    std::vector<std::size_t> path{0};
    used_[0] = true;
    visit(path, 0.0);
    std::sort(found_.begin(), found_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::vector<std::size_t>> out;
    for (auto& f : found_) out.push_back(std::move(f.second));
    return out;
  }

 private:
  // The length a path must not exceed to matter.
  [[nodiscard]] double bound() const { return found_.size() < kPathsPerTry ? limit_ : found_.front().first; }
  static bool longer(const std::pair<double, std::vector<std::size_t>>& a,
                     const std::pair<double, std::vector<std::size_t>>& b) {
    return a.first < b.first;  // a max-heap on the length: the longest kept path in front
  }
  void keep(std::vector<std::size_t> path, double length) {
    found_.push_back({length, std::move(path)});
    std::push_heap(found_.begin(), found_.end(), longer);
    if (found_.size() > kPathsPerTry) {
      std::pop_heap(found_.begin(), found_.end(), longer);
      found_.pop_back();
    }
  }
  void visit(std::vector<std::size_t>& path, double length) {
    if (++expansions_ > kSearchBudget) return;
    const std::size_t at = path.back();
    // The nodes in reach, most promising first, so that short paths are found early and cut the rest.
    std::vector<std::pair<double, std::size_t>> next;
    for (std::size_t k = 1; k < dist_.size(); ++k) {
      if (used_[k] || !sees_[at][k]) continue;
      const double l = length + dist_[at][k];
      if (l + dist_[k][1] <= bound()) next.push_back({l, k});
    }
    std::sort(next.begin(), next.end(), [this](const auto& a, const auto& b) {
      return a.first + dist_[a.second][1] < b.first + dist_[b.second][1];
    });
    for (const auto& [l, k] : next) {
      if (l + dist_[k][1] > bound()) break;  // sorted: none after it can matter either
      if (k == 1) {
        std::vector<std::size_t> done = path;
        done.push_back(1);
        keep(std::move(done), l);
        continue;
      }
      if (path.size() > kMaxVias) continue;
      used_[k] = true;
      path.push_back(k);
      visit(path, l);
      path.pop_back();
      used_[k] = false;
    }
  }
  const std::vector<std::vector<bool>>& sees_;
  double limit_;
  std::vector<std::vector<double>> dist_;
  std::vector<bool> used_;
  long expansions_ = 0;
  std::vector<std::pair<double, std::vector<std::size_t>>> found_;  // a heap while searching
};

}  // namespace

LegTrace DetourPlanner::trace(const VehicleState& start, const LegPlan& plan, const Waypoint& target) const {
  LegTrace out;
  Kinematics k = start.kinematics();
  for (const FlightSegment& planned : plan.segments) {
    FlightSegment seg = planned;
    SegmentTrack track;
    if (seg.ends_at_target) {
      const AimedStraight aim = aimLastStraight(seg, k, target, wind_);
      seg = aim.segment;
      k.heading_rad = aim.heading_rad;
      // Crabbed or not, the last straight holds the ground line to the target.
      const Vec2 a{k.x_m, k.y_m}, b{target.x_m, target.y_m};
      track.shape = SegmentTrack::Shape::Line;
      track.duration_s = 1.0;
      track.ground = [a, b](double t) { return Vec2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; };
      if (trackBreach(*fence_, track, kPlanningBuffer_m)) out.breach = true;
      out.duration_s += seg.duration_s;
      k.x_m = target.x_m;
      k.y_m = target.y_m;
      k.z_m = target.z_m;
      break;
    }
    track = steadyTrack(seg, k, seg.duration_s, wind_);
    if (trackBreach(*fence_, track, kPlanningBuffer_m)) out.breach = true;
    const Vec2 end = track.ground(seg.duration_s);
    k = kinematicsAfter(seg, k, seg.duration_s);
    k.x_m = end.x;
    k.y_m = end.y;
    out.duration_s += seg.duration_s;
  }
  out.end = start;
  out.end.setKinematics(k);
  out.end.airspeed_mps = target.airspeed_mps;
  out.end.t_s = start.t_s + out.duration_s;
  return out;
}

DetourPlanner::Chain DetourPlanner::fly(const VehicleState& start, const Waypoint& target,
                                        const std::vector<Vec2>& path) const {
  // The altitude change is spread over the path in proportion to its horizontal length.
  double total = 0.0;
  Vec2 at{start.x_m, start.y_m};
  for (Vec2 p : path) total += distance(at, p), at = p;
  total += distance(at, {target.x_m, target.y_m});
  Chain chain;
  VehicleState s = start;
  double along = 0.0;
  at = {start.x_m, start.y_m};
  for (std::size_t i = 0; i <= path.size(); ++i) {
    Waypoint sub = target;
    if (i < path.size()) {
      along += distance(at, path[i]);
      at = path[i];
      sub.id = 0;
      sub.name.clear();
      sub.reward = 0.0;
      sub.x_m = path[i].x;
      sub.y_m = path[i].y;
      sub.z_m = start.z_m + (target.z_m - start.z_m) * (total > 0.0 ? along / total : 1.0);
    }
    const LegPlan plan = legs_->plan(s, sub);
    if (!plan.ok()) return chain;
    const LegTrace t = trace(s, plan, sub);
    if (t.breach) return chain;
    chain.duration_s += t.duration_s;
    s = t.end;
    if (i < path.size()) chain.vias.push_back(sub);
  }
  chain.ok = true;
  return chain;
}

std::vector<Vec2> DetourPlanner::corners(double o) const {
  std::vector<Vec2> out;
  for (const FenceGeometry::Zone& z : fence_->zones()) {
    if (z.circle) {
      if (z.inclusion) continue;  // convex from inside: a straight between two points in it stays in it
      const double r = (z.radius_m + o) / std::cos(std::numbers::pi / kCircleSides);
      for (int k = 0; k < kCircleSides; ++k) {
        const double a = 2.0 * std::numbers::pi * k / kCircleSides;
        out.push_back({z.center.x + r * std::cos(a), z.center.y + r * std::sin(a)});
      }
      continue;
    }
    const std::size_t n = z.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 p = z.points[(i + n - 1) % n], v = z.points[i], q = z.points[(i + 1) % n];
      const Vec2 d1 = unit({v.x - p.x, v.y - p.y}), d2 = unit({q.x - v.x, q.y - v.y});
      const double turn = d1.x * d2.y - d1.y * d2.x;  // > 0: convex corner of a counter-clockwise polygon
      // A path bends around an exclusion zone's convex corners and an inclusion zone's re-entrant ones, on
      // the free side: the right of the edges for exclusion, the left for inclusion.
      if (z.inclusion ? turn >= 0.0 : turn <= 0.0) continue;
      const double side = z.inclusion ? 1.0 : -1.0;
      pushCorner(v, {-side * d1.y, side * d1.x}, {-side * d2.y, side * d2.x}, o, out);
    }
  }
  // A corner pushed into another zone (or out of an inclusion zone) is of no use.
  std::erase_if(out, [&](Vec2 c) { return !fence_->keeps(c, kPlanningBuffer_m); });
  return out;
}

DetourPlan DetourPlanner::plan(const VehicleState& start, const Waypoint& target) const {
  DetourPlan out;
  const LegPlan direct = legs_->plan(start, target);
  // A leg the aircraft cannot fly at all fails as it is (stall, thrust, wind); one that keeps the fence
  // needs nothing.
  if (!direct.ok() || !trace(start, direct, target).breach) return out;
  const Vec2 from{start.x_m, start.y_m}, to{target.x_m, target.y_m};
  if (!fence_->keeps(from) || !fence_->keeps(to, kPlanningBuffer_m)) {
    out.failure = FailureReason::Geofence;
    return out;
  }
  const double bank = target.bank_deg * std::numbers::pi / 180.0;
  const double radius = target.airspeed_mps * target.airspeed_mps / (kGravity_mps2 * std::tan(bank));
  for (int attempt = 0; attempt < kTries; ++attempt) {
    const double offset = fence_->margin() + kCornerClearance_m + 0.5 * radius * attempt;
    std::vector<Vec2> nodes{from, to};
    for (Vec2 c : corners(offset)) nodes.push_back(c);
    std::vector<std::vector<bool>> sees(nodes.size(), std::vector<bool>(nodes.size(), false));
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (std::size_t j = i + 1; j < nodes.size(); ++j)
        sees[i][j] = sees[j][i] = fence_->keeps(Segment2{nodes[i], nodes[j]}, kPlanningBuffer_m);
    // Paths up to twice the straight line plus two turn circles: longer ones are not detours but tours.
    const double limit = 2.0 * distance(from, to) + 4.0 * std::numbers::pi * radius;
    Chain best;
    best.duration_s = kInf;
    for (const auto& path : PathSearch(nodes, sees, limit).run()) {
      std::vector<Vec2> vias;
      for (std::size_t k = 1; k + 1 < path.size(); ++k) vias.push_back(nodes[path[k]]);
      if (vias.empty()) continue;  // the straight line is free but the turns are not: needs a detour point
      Chain c = fly(start, target, vias);
      if (c.ok && c.duration_s < best.duration_s) best = std::move(c);
    }
    if (best.ok) {
      out.vias = std::move(best.vias);
      return out;
    }
  }
  out.failure = FailureReason::Geofence;
  return out;
}

}  // namespace pdm
