// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `pdm battery aging` (docs/battery.md, docs/battery.md): the capacity-fade particle filter
// (capacity_fade_filter.h) fitted on the first N cycles of a history, then run forward to a horizon: the
// 5/50/95 % capacity of every later cycle and the cycle at which capacity first falls below a threshold.
// The measurement noise comes from the spread of cycle-to-cycle changes (median absolute deviation); rests
// are the rises above that noise; the rate drift q and the regeneration time constant tau are the pair of a
// small grid with the highest particle-filter likelihood (common random numbers). Future rests come at the
// rate seen in training with sizes drawn from those seen. Deterministic for a seed; single-threaded.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "identification/capacity_history.h"

namespace pdm {

struct AgingOptions {
  int train = 0;          // rows of the history used (the first N)
  double eol_ah = 0.0;    // end-of-life capacity
  int horizon_cycle = 0;  // last cycle predicted; 0: 3 x the file's last cycle
  int samples = 2000;     // particles
  std::uint64_t seed = 1;
};

struct CycleBand {
  int cycle = 0;
  double p5 = 0.0, p50 = 0.0, p95 = 0.0;  // Ah
};

struct AgingForecast {
  std::string model = "fade-regeneration particle filter";
  int train = 0;
  int last_train_cycle = 0;
  double eol_ah = 0.0;
  int horizon_cycle = 0;
  // The first cycle below eol_ah, per quantile; nullopt when that quantile of the samples has not fallen
  // below it by the horizon. When a training cycle is already below, all three are that cycle.
  std::optional<int> eol_p5, eol_p50, eol_p95;
  bool eol_in_training = false;
  std::vector<CycleBand> predicted;  // every cycle after the last training one, to the horizon
  // The model as estimated.
  double noise_ah = 0.0, rate_drift = 0.0, regen_tau_cycles = 0.0;
  double fade_rate_p50_ah = 0.0;  // Ah per cycle at the last training cycle, median over the particles
  std::vector<int> rest_cycles;   // training cycles that follow a rest
  double rest_rate_per_cycle = 0.0;
};

// Throws std::invalid_argument (message names the option) for train outside [3, rows], eol_ah <= 0, a
// horizon before the last training cycle or samples < 1.
[[nodiscard]] AgingForecast forecastAging(const CapacityHistory& history, const AgingOptions& options);

// The capacity of `history` at `cycle` by linear interpolation between the neighbouring rows (clamped).
[[nodiscard]] double capacityAt(const CapacityHistory& history, double cycle);
// The first cycle of `history` below `eol_ah`; nullopt when none is.
[[nodiscard]] std::optional<int> firstCycleBelow(const CapacityHistory& history, double eol_ah);

}  // namespace pdm
