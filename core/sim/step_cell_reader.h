// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reads the cell boundaries of process noise in closed form from the interpolant of the integrator's own
// steps (docs/simulator.md#numerics): the state at each boundary, for the running maximum of the motor
// temperatures and the margin, as a call ending at every boundary would read it. It also watches the
// event functions there: a limit crossed and left again within one step, which the integrator's search
// over the whole step cannot see but a search split at the boundaries would, is located on the
// interpolant. They are evaluated only where the boundary's margin does not already show every limit on
// its safe side. One per simulator (not thread-safe); borrows the integrator, the dynamics and the offset.
#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include "model/vehicle_model.h"
#include "sim/disturbance_path.h"
#include "sim/integrator.h"
#include "sim/noise_offset.h"
#include "sim/vehicle_state.h"

namespace pdm {

class StepCellReader {
 public:
  // An event a boundary showed: where it was located, and +1 / -1 per event function that crossed there.
  struct Event {
    double t_s = 0.0;
    std::vector<int> roots;
  };

  StepCellReader(Integrator& integrator, OdeSystem& system, NoiseOffset& offset, const VehicleModel& model);

  // CVODE's own search covered the integration up to its last return, whose state the integrator holds.
  void checkpoint(double t_s);
  void forget() { checked_ = false; }  // a restart: nothing is checked yet
  // Reads into s every boundary of `path` after s.t_s and before t_next within the step that `adv` ended
  // (before its event: that comes first), advancing s.t_s. Returns the first crossing `is_failure` accepts
  // that a boundary shows, with s at it; crossings it does not accept (a limit left) are passed by.
  template <class IsFailure>
  std::optional<Event> read(const Integrator::Advance& adv, double t_next, const DisturbancePath& path,
                            VehicleState& s, IsFailure is_failure);

 private:
  static constexpr double kTimeEps = 1e-9;
  // A time in (t_lo, t_hi] where an event whose sign at t_hi differs from g_lo crosses, by bisection on the
  // interpolant, with the crossing's roots.
  Event locate(double t_lo, double t_hi, const std::vector<double>& g_lo);
  // The state y = u + Z at t_s read into s, with its margin.
  void readInto(double t_s, const double* u, VehicleState& s);
  // The state y = u + Z at t_s into y (kStateSize values); returns its margin.
  double stateAt(double t_s, const double* u, double* y);
  // s takes the state y at t_s and its margin into its running minimum.
  static void store(double t_s, const double* y, double margin, VehicleState& s);
  // The event functions at the last check, and whether every limit's (all but the target's) is >= 0.
  void setChecked(const std::vector<double>& g);

  Integrator& integrator_;
  OdeSystem& system_;
  NoiseOffset& offset_;
  const VehicleModel& model_;
  bool checked_ = false;
  // The margin's limits are the event functions' (same temperatures, voltage and charge, positive
  // spans), so margin > 0 puts every limit's event function above 0. False for a vehicle whose spans
  // are not positive: then every boundary evaluates them.
  bool margin_implies_safe_limits_ = false;
  bool checked_limits_safe_ = false;
  double t_checked_ = 0.0;
  std::vector<double> g_checked_, g_;
  std::vector<double> u_;  // the state at a boundary (kept: read() runs once per step)
};

template <class IsFailure>
std::optional<StepCellReader::Event> StepCellReader::read(const Integrator::Advance& adv, double t_next,
                                                          const DisturbancePath& path, VehicleState& s,
                                                          IsFailure is_failure) {
  const bool event = adv.status != Integrator::Status::ReachedTime;
  std::vector<double>& u = u_;
  std::array<double, kStateSize> y;
  while (true) {
    const double b = path.nextCellStart(s.t_s);
    if (!(b < t_next - kTimeEps) || (event ? !(b < adv.t) : b > adv.t)) return std::nullopt;
    integrator_.interpolate(b, u.data());
    const double margin = stateAt(b, u.data(), y.data());
    if (checked_) {
      // A positive margin puts every limit on its safe side (margin_implies_safe_limits_): when they were
      // there at the last check too, no limit's sign changed and the event functions need no evaluation.
      // The target's is monotone and the integrator stops where it crosses, so before adv.t its sign holds.
      if (!(margin > 0.0 && margin_implies_safe_limits_ && checked_limits_safe_)) {
        system_.roots(b, u.data(), g_.data());
        bool crossed = false;
        for (std::size_t i = 0; i < g_.size(); ++i)
          crossed = crossed || (g_checked_[i] < 0.0) != (g_[i] < 0.0);
        if (crossed) {
          Event e = locate(t_checked_, b, g_checked_);
          if (is_failure(e.roots)) {
            integrator_.interpolate(e.t_s, u.data());
            readInto(e.t_s, u.data(), s);
            return e;
          }
        }
        setChecked(g_);
      }
      t_checked_ = b;
    }
    store(b, y.data(), margin, s);
  }
}

}  // namespace pdm
