// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/sample_set.h"

#include "uncertainty/sample_problem.h"

namespace pdm {

SampleSet::SampleSet(std::shared_ptr<const ReplanningProblem> nominal, const UncertaintySettings& settings,
                     std::uint64_t seed, SampleStream stream, int count)
    : nominal_(std::move(nominal)), settings_(settings), seed_(seed), stream_(stream) {
  const SampleDrawer drawer(*nominal_, settings_);
  for (int i = 0; i < count; ++i) {
    const auto index = static_cast<std::uint64_t>(i);
    draws_.push_back(drawer.draw(seed_, stream_, index));
    problems_.push_back(makeSampleProblem(*nominal_, draws_.back(),
                                          makeDisturbancePath(settings_, nominal_->start.t_s, seed_, stream_, index)));
  }
}

std::shared_ptr<const ReplanningProblem> SampleSet::makeSample(const ReplanningProblem& nominal,
                                                               const SampleDrawer& drawer,
                                                               const UncertaintySettings& settings,
                                                               std::uint64_t seed, SampleStream stream,
                                                               std::uint64_t index) {
  return makeSampleProblem(nominal, drawer.draw(seed, stream, index),
                           makeDisturbancePath(settings, nominal.start.t_s, seed, stream, index));
}

}  // namespace pdm
