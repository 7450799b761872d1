// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/track_fence_check.h"

#include <algorithm>
#include <cmath>

#include "model/atmosphere.h"

namespace pdm {
namespace {

constexpr double kChord_m = 10.0;

// The first chord that breaks the fence, with its clearance raised by the bow of the curve over it.
std::optional<double> chordBreach(const FenceGeometry& fence, const SegmentTrack& t, double extra_m) {
  if (!(t.duration_s > 0.0))
    return fence.keeps(t.ground(0.0), extra_m) ? std::nullopt : std::optional<double>(0.0);
  const double speed = std::max(t.ground_speed_mps, 1.0);
  const int n = std::max(1, static_cast<int>(std::ceil(speed * t.duration_s / kChord_m)));
  const double step = t.duration_s / n;
  const double chord = speed * step;
  const double bow = t.shape == SegmentTrack::Shape::Line ? 0.0 : chord * chord * t.curvature_per_m / 8.0;
  Vec2 a = t.ground(0.0);
  for (int i = 1; i <= n; ++i) {
    const Vec2 b = t.ground(i == n ? t.duration_s : i * step);
    if (!fence.keeps(Segment2{a, b}, extra_m + bow)) return (i - 1) * step;
    a = b;
  }
  return std::nullopt;
}

}  // namespace

SegmentTrack steadyTrack(const FlightSegment& seg, const Kinematics& k0, double duration_s,
                         const WindVector& wind) {
  SegmentTrack t;
  t.duration_s = std::max(0.0, duration_s);
  const double v = std::max(k0.airspeed_mps, k0.airspeed_mps + seg.accel_mps2 * t.duration_s);
  t.ground_speed_mps = v + wind.speed();
  t.ground = [seg, k0, wind](double s) {
    const Kinematics k = kinematicsAfter(seg, k0, s);
    return Vec2{k.x_m + wind.east_mps * s, k.y_m + wind.north_mps * s};
  };
  const bool turning = seg.kind != SegmentKind::Accelerate && seg.turn_sign != 0;
  if (!turning) {
    t.shape = SegmentTrack::Shape::Line;  // a straight, drifting at a constant velocity, stays straight
    return t;
  }
  const double rate = kGravity_mps2 * std::tan(seg.bank_rad) / k0.airspeed_mps;
  const double r = k0.airspeed_mps * std::cos(seg.gamma_rad) / rate;
  if (wind.calm()) {
    const double sgn = seg.turn_sign;
    const Vec2 c{k0.x_m - sgn * r * std::sin(k0.heading_rad), k0.y_m + sgn * r * std::cos(k0.heading_rad)};
    t.shape = SegmentTrack::Shape::Arc;
    t.arc = {c, r, std::atan2(k0.y_m - c.y, k0.x_m - c.x), sgn * rate * t.duration_s};
    t.curvature_per_m = 1.0 / r;
    return t;
  }
  // Ground velocity g = a + w with |a| = v_h turning at `rate`: curvature |g x g'| / |g|^3 <= rate v_h / (v_h
  // - w)^2.
  const double v_h = k0.airspeed_mps * std::cos(seg.gamma_rad);
  const double slow = std::max(1.0, v_h - wind.speed());
  t.shape = SegmentTrack::Shape::Curve;
  t.curvature_per_m = rate * v_h / (slow * slow);
  return t;
}

std::optional<double> trackBreach(const FenceGeometry& fence, const SegmentTrack& track, double extra_m) {
  if (fence.empty()) return std::nullopt;
  switch (track.shape) {
    case SegmentTrack::Shape::Line:
      if (fence.keeps(Segment2{track.ground(0.0), track.ground(track.duration_s)}, extra_m))
        return std::nullopt;
      break;
    case SegmentTrack::Shape::Arc:
      if (fence.keeps(track.arc, extra_m)) return std::nullopt;
      break;
    case SegmentTrack::Shape::Curve:
      break;
  }
  // Broken somewhere (or a curve): find where, chord by chord; a breach the exact test saw but the chords
  // miss (a graze between two of them) is put at the segment's start.
  const std::optional<double> at = chordBreach(fence, track, extra_m);
  if (at || track.shape == SegmentTrack::Shape::Curve) return at;
  return 0.0;
}

}  // namespace pdm
