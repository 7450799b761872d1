// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Common random numbers (docs/uncertainty.md section 3,
// docs/formats.md#prediction-under-uncertainty-the-command-line): every random value of sample i is drawn
// from its own generator, seeded by domain-separated hashing of (seed, stream, i, source[, cell]). Planning
// samples, evaluation samples, the truth of a flight, its sensor noise and its belief filter are separate
// streams, so none equals another; each uncertain source has its own generator, so a source whose sigma is 0
// draws nothing and changes no other draw; and sample i is the same for every route, planner and thread
// count.
#include <cstdint>

#include "mission/seeded_random.h"

namespace pdm {

enum class SampleStream : std::uint64_t {
  Planning = 1,    // pdm plan --risk, pdm predict
  Evaluation = 2,  // out-of-sample evaluation (plan --eval-samples)
  Truth = 3,       // the hidden truth of a flight (pdm fly)
  Sensors = 4,     // the telemetry noise of a flight (seeded from its truth seed)
  Filter = 5,      // the belief filter's own choices in a flight: resampling and jitter
};

// Source keys of the scalar draws (with a fault index added for per-fault sources) and of the paths.
enum class SampleSource : std::uint64_t {
  Soc = 1,
  BatteryTemp,
  Motor1Temp,
  Motor2Temp,
  Capacity,
  Resistance,
  HeatTransfer,
  WindSpeed,
  WindDirection,
  Ambient,
  FaultEfficiency = 100,
  FaultGrowth = 200,
  Gust = 1000,
  ProcessNoise = 2000,
};

[[nodiscard]] SeededRandom sampleRandom(std::uint64_t seed, SampleStream stream, std::uint64_t index,
                                        std::uint64_t source);
[[nodiscard]] SeededRandom cellRandom(std::uint64_t seed, SampleStream stream, std::uint64_t index,
                                      std::uint64_t source, std::uint64_t cell);
// The same generator in two steps, for a path's thousands of cells: the key of (seed, stream, index, source)
// once, then cell by cell (cellRandom(pathKey(s, st, i, src), k) == cellRandom(s, st, i, src, k)).
[[nodiscard]] std::uint64_t pathKey(std::uint64_t seed, SampleStream stream, std::uint64_t index,
                                    std::uint64_t source);
[[nodiscard]] SeededRandom cellRandom(std::uint64_t path_key, std::uint64_t cell);

}  // namespace pdm
