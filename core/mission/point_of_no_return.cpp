// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/point_of_no_return.h"

#include <cmath>
#include <stdexcept>

namespace pdm {
namespace {

// Mission times closer than this are the same instant (leg ends, fault onsets).
constexpr double kSameTime_s = 1e-6;

class ReturnProbe {
 public:
  ReturnProbe(Simulator& sim, const Waypoint& home, const std::vector<FlownLeg>& legs)
      : sim_(sim), home_(home), legs_(legs) {}

  // Whether a direct return from the flight's state at t_s gets home; keeps that state.
  bool succeeds(double t_s) {
    last_ = stateOfFlightAt(sim_, legs_, t_s);
    ++returns_;
    return sim_.flyLeg(last_, home_).ok();
  }
  [[nodiscard]] const VehicleState& lastState() const { return last_; }
  [[nodiscard]] long returns() const { return returns_; }

 private:
  Simulator& sim_;
  const Waypoint& home_;
  const std::vector<FlownLeg>& legs_;
  VehicleState last_;
  long returns_ = 0;
};

}  // namespace

VehicleState stateOfFlightAt(Simulator& sim, const std::vector<FlownLeg>& legs, double t_s) {
  for (const FlownLeg& leg : legs) {
    if (t_s > leg.end.t_s + kSameTime_s) continue;
    VehicleState s;
    if (t_s <= leg.start.t_s + kSameTime_s)
      s = leg.start;
    else if (t_s >= leg.end.t_s - kSameTime_s)
      s = leg.end;
    else
      s = sim.flyLegFor(leg.start, leg.target, t_s - leg.start.t_s).end;
    // flyLegFor stops at t_s before it applies a fault due exactly then; the flight applies it at once.
    for (const TimedFault& f : sim.timedFaults())
      if (std::abs(f.onset_s - s.t_s) < kSameTime_s) s.drive = driveAt(sim.timedFaults(), sim.model().params(), f.onset_s);
    return s;
  }
  throw std::out_of_range("stateOfFlightAt: the time is after the flight's end");
}

PointOfNoReturn findPointOfNoReturn(Simulator& sim, const Waypoint& home, const std::vector<FlownLeg>& legs,
                                    double from_t_s, const NoReturnOptions& options) {
  PointOfNoReturn out;
  if (legs.empty() || !(options.resolution_s > 0.0)) return out;
  const double step = options.scan_step_s > 0.0 ? options.scan_step_s : sim.options().dt_s;
  const double end_t = legs.back().end.t_s;
  const bool home_reached = legs.back().arrived() && legs.back().target.id == home.id;
  ReturnProbe probe(sim, home, legs);

  // Probe times: every step from from_t_s before the end; the end itself when the flight failed there (a
  // flight that lands needs no return).
  std::vector<double> times;
  for (long k = 0;; ++k) {
    const double t = from_t_s + static_cast<double>(k) * step;
    if (t >= end_t - kSameTime_s) break;
    times.push_back(t);
  }
  if (!home_reached && end_t >= from_t_s - kSameTime_s) times.push_back(end_t);

  bool all_ok = true, inside = false;
  double last_ok_t = 0.0;
  VehicleState last_ok;
  for (double t : times) {
    if (probe.succeeds(t)) {
      inside = true;
      last_ok_t = t;
      last_ok = probe.lastState();
      continue;
    }
    all_ok = false;
    if (!inside) continue;
    // The first interval ends in (last_ok_t, t): bisect it.
    double good = last_ok_t, bad = t;
    while (bad - good > options.resolution_s) {
      const double mid = 0.5 * (good + bad);
      if (probe.succeeds(mid)) {
        good = mid;
        last_ok = probe.lastState();
      } else {
        bad = mid;
      }
    }
    out.kind = PointOfNoReturn::Kind::At;
    out.t_s = good;
    out.x_m = last_ok.x_m;
    out.y_m = last_ok.y_m;
    out.direct_returns = probe.returns();
    return out;
  }
  out.direct_returns = probe.returns();
  if (!inside) return out;  // Never
  if (all_ok && home_reached) {
    out.kind = PointOfNoReturn::Kind::Always;
    return out;
  }
  // The interval runs to the flight's end: its failure (probed last) or, after a late start, the landing.
  const VehicleState& end = home_reached ? legs.back().end : last_ok;
  out.kind = PointOfNoReturn::Kind::At;
  out.t_s = home_reached ? end_t : last_ok_t;
  out.x_m = end.x_m;
  out.y_m = end.y_m;
  return out;
}

}  // namespace pdm
