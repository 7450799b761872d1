// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/prediction_summary.h"

#include <functional>

#include "mission/uncertainty_settings.h"

namespace pdm {

std::string_view predictionMethodName(PredictionMethod m) {
  return m == PredictionMethod::Unscented ? "ut" : "mc";
}

PredictionSummary summarizeOutcomes(const std::vector<SampleOutcome>& outcomes, std::uint64_t seed, double risk) {
  PredictionSummary p;
  p.method = PredictionMethod::MonteCarlo;
  p.samples = static_cast<int>(outcomes.size());
  p.seed = seed;
  p.risk = risk;
  int failures = 0;
  std::vector<double> failure_times;
  for (const SampleOutcome& o : outcomes) {
    if (!o.failed()) continue;
    ++failures;
    ++p.failure_reasons[std::string(failureReasonName(o.failure))];
    failure_times.push_back(o.failure_time_s);
  }
  p.failures = failures;
  p.allowed = UncertaintySettings::allowedFailures(risk, p.samples);
  p.p_failure = p.samples > 0 ? static_cast<double>(failures) / p.samples : 0.0;
  p.p_failure_upper = clopperPearsonUpper(failures, p.samples);
  p.within_risk = failures <= *p.allowed;
  auto of = [&](const std::function<double(const SampleOutcome&)>& get) {
    std::vector<double> v;
    v.reserve(outcomes.size());
    for (const SampleOutcome& o : outcomes) v.push_back(get(o));
    return summarize(std::move(v)).value_or(Summary{});
  };
  p.reward = of([](const SampleOutcome& o) { return o.reward; });
  p.reward_collected = of([](const SampleOutcome& o) { return o.reward_collected; });
  p.soc_end = of([](const SampleOutcome& o) { return o.soc_end; });
  p.max_motor_temp_c = of([](const SampleOutcome& o) { return o.max_motor_temp_c; });
  p.duration_s = of([](const SampleOutcome& o) { return o.duration_s; });
  p.energy_index_end = of([](const SampleOutcome& o) { return o.energy_index_end; });
  p.health_index_end = of([](const SampleOutcome& o) { return o.health_index_end; });
  p.margin = of([](const SampleOutcome& o) { return o.margin; });
  p.failure_time_s = summarize(failure_times);
  return p;
}

}  // namespace pdm
