// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The vehicle's sensors (docs/mission_loop.md#what-is-simulated): adds independent Gaussian noise of the `sensors`
// block's standard deviations to each measured value of a truth sample; the guidance state passes through
// noise-free. Sample k's noise is a pure function of (seed, k) on the sensors stream, so the telemetry does
// not depend on how the flight is stepped. Immutable; thread-safe.
#include <cstdint>

#include "loop/telemetry_sample.h"
#include "loop/truth_sample.h"
#include "mission/loop_settings.h"

namespace pdm {

class SensorModel {
 public:
  SensorModel(const SensorSettings& settings, std::uint64_t seed);

  [[nodiscard]] TelemetrySample measure(const TruthSample& truth) const;
  [[nodiscard]] const SensorSettings& settings() const { return settings_; }

 private:
  SensorSettings settings_;
  std::uint64_t seed_;
};

}  // namespace pdm
