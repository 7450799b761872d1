// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Constant-current discharges from an uncertain initial state of charge (`pdm battery --samples`): the SoC
// of sample i is Gaussian around the mean, truncated to (0, 1] by resampling, drawn from the planning
// stream's SoC source of (seed, i). The simplest case with a known answer: the end of discharge is
// increasing in the initial SoC, so its quantiles are the discharge times at the SoC's quantiles. A pure
// function.
#include <cstdint>
#include <vector>

#include "sim/battery_discharge.h"

namespace pdm {

struct SampledDischarge {
  std::vector<double> initial_soc;  // per sample
  std::vector<double> eod_s;        // per sample; only those that reached end of discharge
  int not_reached = 0;
};

[[nodiscard]] SampledDischarge sampledDischarge(const BatteryParams& params, DischargeOptions options,
                                                double soc_sigma, int samples, std::uint64_t seed);

}  // namespace pdm
