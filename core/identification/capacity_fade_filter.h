// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The capacity-fade model of `pdm battery aging` (docs/battery.md) tracked by a bootstrap particle filter.
// Each particle is a hypothesis about the cell: a trend level L (Ah) that falls by a positive fade rate every
// cycle, the log of that rate u (a random walk: the fade may speed up or slow down), and a regeneration g
// (Ah) that a rest adds and that then decays with time constant tau cycles:
//   u_k = u_{k-1} + q sqrt(dk) eta,   L_k = L_{k-1} - e^u_k dk,   g_k = rho^dk g_{k-1} (+ J at a rest),
//   capacity_k = L_k + g_k + sigma eps,   rho = exp(-1 / tau).
// A rest shows as a rise of the measured capacity; its cycle and size are given (found beforehand), and each
// particle draws J uniformly in [0, 2 x the rise]. Deterministic for a seed; single-threaded, no shared
// state.
#include <cstdint>
#include <vector>

#include "identification/capacity_history.h"

namespace pdm {

struct FadeParticle {
  double level_ah = 0.0;
  double log_rate = 0.0;  // ln of the fade rate in Ah per cycle
  double regen_ah = 0.0;
};

struct FadeFilterSettings {
  double noise_ah = 0.005;           // sigma, the measurement noise of one capacity
  double rate_drift = 0.05;          // q, per sqrt(cycle)
  double regen_tau_cycles = 4.0;     // tau
  double initial_log_rate = -6.0;    // prior mean of u at the first cycle
  double initial_log_rate_sd = 1.0;  // prior spread of u (a factor e either way)
  int particles = 2000;
  std::uint64_t seed = 1;
};

struct FadeFilterResult {
  std::vector<FadeParticle> particles;  // after the last training cycle, equally weighted
  double log_likelihood = 0.0;          // of the training capacities under these settings
};

// Filters the first `train` rows of `history`. `rest_rows[i]` true: a rest came before row i and the
// capacity rose by `rise_ah[i]` from the row before. Throws std::invalid_argument for sizes that disagree.
[[nodiscard]] FadeFilterResult filterCapacityFade(const CapacityHistory& history, int train,
                                                  const std::vector<bool>& rest_rows,
                                                  const std::vector<double>& rise_ah,
                                                  const FadeFilterSettings& settings);

// One step of the model over `cycles` cycles (> 0), without measurement.
void propagateFade(FadeParticle& p, double cycles, double rate_drift, double regen_tau_cycles,
                   double normal_draw);

}  // namespace pdm
