// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Draws the scalar uncertain quantities of a replanning problem from its `uncertainty` block: each source
// with a sigma > 0 is one Gaussian dimension around its expected value, truncated to its physical range by
// resampling (efficiency in (0, eta_nominal], SoC in (0, 1], factors > 0, growth and wind speed >= 0). Monte
// Carlo draws sample i from the common random numbers of (seed, stream, i); the unscented transform asks for
// the draw at given standard-normal coordinates. Immutable after construction; thread-safe.
#include <cstdint>
#include <string>
#include <vector>

#include "mission/replanning_problem.h"
#include "mission/uncertainty_settings.h"
#include "uncertainty/sample_draw.h"
#include "uncertainty/sample_streams.h"

namespace pdm {

class SampleDrawer {
 public:
  SampleDrawer(const ReplanningProblem& nominal, const UncertaintySettings& settings);

  // The expected values: the deterministic forecast.
  [[nodiscard]] const SampleDraw& nominal() const { return nominal_; }
  // Sample i of a stream.
  [[nodiscard]] SampleDraw draw(std::uint64_t seed, SampleStream stream, std::uint64_t index) const;
  // The Gaussian dimensions with sigma > 0, in a fixed order (the unscented transform's axes).
  [[nodiscard]] std::size_t dimensions() const { return dims_.size(); }
  [[nodiscard]] std::string dimensionName(std::size_t d) const;
  // The draw at standard-normal coordinates z (one per dimension), each clamped into its range.
  [[nodiscard]] SampleDraw at(const std::vector<double>& z) const;

 private:
  enum class Kind { Soc, BatteryTemp, Motor1Temp, Motor2Temp, Efficiency, Growth, Capacity, Resistance,
                    HeatTransfer, WindSpeed, WindDirection, Ambient };
  struct Dimension {
    Kind kind;
    int fault = -1;  // Efficiency, Growth
    double sigma = 0.0;
  };
  [[nodiscard]] std::uint64_t sourceKey(const Dimension& d) const;
  [[nodiscard]] double expected(const Dimension& d) const;
  // Whether the value lies in the dimension's physical range.
  [[nodiscard]] bool valid(const Dimension& d, double value) const;
  [[nodiscard]] double clampToRange(const Dimension& d, double value) const;
  void set(const Dimension& d, double value, SampleDraw& out) const;

  SampleDraw nominal_;
  std::vector<Dimension> dims_;
  double start_soc_ = 1.0;
  double eta_nominal_ = 0.85;
};

}  // namespace pdm
