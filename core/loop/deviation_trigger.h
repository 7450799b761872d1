// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// DM's second trigger (docs/mission_loop.md#dm-decisions): the chosen route's predicted band (dm.deviation_band
// quantiles of SoC and of each motor's temperature, stored when the route was chosen) against the belief's
// estimates as the flight goes on. The band is that of the vehicle's paths; an estimate carries its own
// error besides (the filter's spread, the propagator's model error), so the band is widened by a margin:
// `sds` of the estimate's standard deviation, at least a floor per quantity. Without it a truth that is a
// perfectly ordinary draw replans whenever its path grazes a 1 % quantile (measured: 5 deviation replannings
// in a healthy paper-10 flight). It fires when an estimate stays outside its widened band for
// dm.deviation_samples consecutive samples and at least dm.min_replan_interval_s have passed since the last
// replanning. Hysteresis: after firing it is disarmed until the estimates have been back inside the (new)
// band for dm.deviation_samples consecutive samples, so a belief sitting on the band's edge cannot toggle it
// (PX4's remaining-time failsafe did without either). Not thread-safe; one per flight.
#include <optional>
#include <string>
#include <vector>

#include "mission/loop_settings.h"
#include "uncertainty/banded_curves.h"

namespace pdm {

struct DeviationObservation {
  double t_s = 0.0;
  double soc = 0.0;
  double motor1_temp_c = 0.0;
  double motor2_temp_c = 0.0;
  double soc_sd = 0.0;  // the estimates' standard deviations
  double motor1_temp_sd_c = 0.0;
  double motor2_temp_sd_c = 0.0;
};

struct DeviationMargins {
  double sds = 3.0;
  double soc_floor = 0.03;    // 3 % of charge: about three times the filter's error on a matching truth
  double temp_floor_c = 1.0;  // two sensor sigmas of 0.5 C
};

struct DeviationFiring {
  double t_s = 0.0;
  std::string quantity;  // "soc", "motor1_temp_c" or "motor2_temp_c"
  double value = 0.0;
  double band_lo = 0.0, band_hi = 0.0;
  double margin = 0.0;  // the widening it was judged with
};

class DeviationTrigger {
 public:
  explicit DeviationTrigger(const DmSettings& settings, DeviationMargins margins = {})
      : settings_(settings), margins_(margins) {}

  // The band of the route just chosen: `curves` built with quantiles {lo, hi} (in that order).
  void setBand(const BandedCurves& curves);
  void clear() { has_band_ = false; }
  [[nodiscard]] bool hasBand() const { return has_band_; }
  [[nodiscard]] bool armed() const { return armed_; }
  // One sample; `last_replan_s` the time of the last replanning (or of take-off).
  std::optional<DeviationFiring> update(const DeviationObservation& o, double last_replan_s);
  // The band of `quantity` at t (held at its ends), as {lo, hi}, without the margin.
  [[nodiscard]] std::pair<double, double> bandAt(int quantity, double t_s) const;

 private:
  DmSettings settings_;
  DeviationMargins margins_;
  bool has_band_ = false;
  std::vector<double> t_s_;
  std::vector<double> lo_[3], hi_[3];  // soc, motor 1, motor 2
  int outside_ = 0;
  int inside_ = 0;
  bool armed_ = true;
};

}  // namespace pdm
