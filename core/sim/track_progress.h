// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Progress along the ground track of a crabbed last straight in gusty wind: within each 1 s cell of the
// sample's disturbance path the wind is constant, so the along-track ground speed is too, and the distance
// flown is piecewise linear in time (exact for the held gusts; no integrator stop is needed: the target's
// event function stays continuous). A cell whose wind leaves <= 1 m/s over the ground ends the leg with a
// wind failure at its start. Built once per segment by the simulator; immutable afterwards.
#include <limits>
#include <vector>

#include "sim/disturbance_path.h"
#include "sim/last_straight.h"

namespace pdm {

class TrackProgress {
 public:
  // The straight starts at t0_s with `length_m` of ground track in direction track_rad to fly at
  // horizontal airspeed v_h in mean wind `mean` plus the gusts of `path` (nullptr or no gusts: mean only).
  TrackProgress(double t0_s, double length_m, double track_rad, double v_h, const WindVector& mean,
                const DisturbancePath* path);

  // Ground distance flown along the track by time t (>= t0).
  [[nodiscard]] double distanceAt(double t_s) const;
  // The air heading (crab) held at time t.
  [[nodiscard]] double airHeadingAt(double t_s) const;
  // When a cell's wind stops the aircraft (infinity when none before the target).
  [[nodiscard]] double windFailureTime() const { return failure_s_; }
  // When the target would be reached (infinity with a wind failure first).
  [[nodiscard]] double arrivalTime() const { return arrival_s_; }

 private:
  struct Piece {
    double t0_s, s0_m, speed_mps;
    CrabVector crab;  // its heading's atan2 waits for airHeadingAt: most cells are never asked
  };
  [[nodiscard]] const Piece& pieceAt(double t_s) const;

  double track_rad_, ux_, uy_;  // the track's direction and its unit vector
  std::vector<Piece> pieces_;
  double failure_s_ = std::numeric_limits<double>::infinity();
  double arrival_s_ = std::numeric_limits<double>::infinity();
};

}  // namespace pdm
