// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Where the ground track of one flight segment first breaks a geofence (docs/simulator.md, "Geofences"):
// a straight, a speed change or a calm-air turn or helix circle is tested exactly as a segment or an arc
// (mission/plane_geometry.h); a turn drifting in wind, or any segment pushed by gusts, as chords at most
// 10 m long whose clearance is raised by the most the curve can bow out between them (chord^2 kappa / 8,
// kappa the curvature bound given). The breach time is resolved to the chord where it happens. Pure
// functions; thread-safe.
#include <functional>
#include <optional>

#include "mission/fence_geometry.h"
#include "sim/flight_segment.h"
#include "sim/segment_kinematics.h"
#include "sim/wind.h"

namespace pdm {

struct SegmentTrack {
  enum class Shape { Line, Arc, Curve };
  Shape shape = Shape::Line;
  double duration_s = 0.0;
  std::function<Vec2(double)> ground;  // ground position t seconds into the segment, t in [0, duration]
  Arc2 arc;                            // Shape::Arc
  double curvature_per_m = 0.0;        // Shape::Curve: a bound on the ground track's curvature
  double ground_speed_mps = 0.0;       // a bound on the ground speed (chord lengths)
};

// The track of `seg` flown from `k0` for duration_s in a steady wind (no gusts): exact in calm air.
[[nodiscard]] SegmentTrack steadyTrack(const FlightSegment& seg, const Kinematics& k0, double duration_s,
                                       const WindVector& wind);
// Seconds into the segment at which the track first comes closer than margin + extra_m to a zone's
// boundary on the wrong side (or crosses it); nothing when it keeps the fence all along.
[[nodiscard]] std::optional<double> trackBreach(const FenceGeometry& fence, const SegmentTrack& track,
                                                double extra_m = 0.0);

}  // namespace pdm
