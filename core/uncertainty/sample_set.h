// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// K uncertainty samples of one replanning problem, each a problem of its own (uncertainty/sample_problem.h),
// drawn with common random numbers: sample i is a pure function of (seed, stream, i), so every route, planner
// and thread count sees the same K draws. Samples start where the nominal problem starts (the replanning
// point); their noise paths live on the 1 s grid from there. Immutable after construction; shared
// (std::shared_ptr<const>) by the evaluator's threads.
#include <cstdint>
#include <memory>
#include <vector>

#include "mission/replanning_problem.h"
#include "mission/uncertainty_settings.h"
#include "uncertainty/sample_drawer.h"
#include "uncertainty/sample_streams.h"

namespace pdm {

class SampleSet {
 public:
  SampleSet(std::shared_ptr<const ReplanningProblem> nominal, const UncertaintySettings& settings,
            std::uint64_t seed, SampleStream stream, int count);

  [[nodiscard]] std::size_t size() const { return problems_.size(); }
  [[nodiscard]] const std::shared_ptr<const ReplanningProblem>& problem(std::size_t i) const { return problems_[i]; }
  [[nodiscard]] const SampleDraw& draw(std::size_t i) const { return draws_[i]; }
  [[nodiscard]] const ReplanningProblem& nominal() const { return *nominal_; }
  [[nodiscard]] const UncertaintySettings& settings() const { return settings_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  [[nodiscard]] SampleStream stream() const { return stream_; }

  // Sample `index` of (seed, stream) alone, without a set (the Monte-Carlo workers build theirs one by one).
  [[nodiscard]] static std::shared_ptr<const ReplanningProblem> makeSample(const ReplanningProblem& nominal,
                                                                          const SampleDrawer& drawer,
                                                                          const UncertaintySettings& settings,
                                                                          std::uint64_t seed, SampleStream stream,
                                                                          std::uint64_t index);

 private:
  std::shared_ptr<const ReplanningProblem> nominal_;
  UncertaintySettings settings_;
  std::uint64_t seed_;
  SampleStream stream_;
  std::vector<SampleDraw> draws_;
  std::vector<std::shared_ptr<const ReplanningProblem>> problems_;
};

}  // namespace pdm
