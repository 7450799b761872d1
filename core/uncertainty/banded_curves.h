// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The predicted curves of a route under uncertainty (docs/uncertainty.md section 4): on a common time grid, the
// 5 / 50 / 95 % quantiles and the mean of each quantity over all samples, plus any further quantiles asked
// for (the mission loop's deviation band, 1 / 99 % by default), a sample held at its last value after it
// failed or landed, and the share of samples not (yet) failed. Built from per-sample tracks by
// bandedCurves(); plain data afterwards.
#include <array>
#include <string_view>
#include <vector>

#include "sim/trajectory.h"

namespace pdm {

// The quantities with bands, in the column order of `predict --csv`.
enum class BandQuantity { Soc, Voltage, BatteryTemp, Motor1Temp, Motor2Temp, EnergyIndex, HealthIndex, Count };
inline constexpr std::size_t kBandQuantities = static_cast<std::size_t>(BandQuantity::Count);
[[nodiscard]] std::string_view bandQuantityName(BandQuantity q);  // soc, voltage_v, ...
[[nodiscard]] double bandValue(const TrajectorySample& s, BandQuantity q);

struct Band {
  std::vector<double> p5, p50, p95, mean;
  std::vector<std::vector<double>> quantiles;  // [j][k]: BandedCurves::quantiles[j] at t_s[k]
};

struct BandedCurves {
  std::vector<double> t_s;
  std::array<Band, kBandQuantities> bands;
  std::vector<double> alive_fraction;  // share of samples that have not failed by t
  std::vector<double> quantiles;       // the further quantiles of every band, in [0, 1]
  [[nodiscard]] const Band& band(BandQuantity q) const { return bands[static_cast<std::size_t>(q)]; }
};

// One sample's track: its recorded trajectory and whether (and when) it failed.
struct SampleTrack {
  Trajectory trajectory;
  bool failed = false;
  double failure_time_s = 0.0;
};

// The curves of `tracks` on the grid t0, t0 + dt, ... up to the last sample's end (dt > 0), with the
// further `quantiles` (each in [0, 1], type 7 as everywhere) beside p5 / p50 / p95 / mean.
[[nodiscard]] BandedCurves bandedCurves(const std::vector<SampleTrack>& tracks, double t0_s, double dt_s,
                                        const std::vector<double>& quantiles = {});

}  // namespace pdm
