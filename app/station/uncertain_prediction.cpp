// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertain_prediction.h"

#include "parallel/worker_pool.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "uncertainty/risk_point_of_no_return.h"

namespace pdm::station {

std::shared_ptr<const UncertainPrediction> predictUncertain(const std::shared_ptr<const ReplanningProblem>& nominal,
                                                            const std::vector<int>& route,
                                                            const UncertainOptions& options) {
  const auto& settings = nominal->scenario.uncertainty;
  if (!settings || options.samples < 1) return nullptr;
  MonteCarloOptions mc;
  mc.samples = options.samples;
  mc.seed = nominal->scenario.simulation.seed;
  mc.stream = SampleStream::Evaluation;
  mc.threads = WorkerPool::hardwareThreads();
  mc.risk = options.risk > 0.0 ? options.risk : settings->risk;
  mc.curves = true;
  mc.curve_dt_s = options.curve_dt_s;
  mc.control = options.control;
  MonteCarloResult r = predictMonteCarlo(nominal, *settings, route, mc);
  if (r.cancelled || !r.curves) return nullptr;
  auto out = std::make_shared<UncertainPrediction>();
  out->summary = std::move(r.summary);
  out->curves = std::move(*r.curves);
  for (const SampleOutcome& o : r.outcomes)
    if (o.failed()) out->failures.push_back({o.end_x_m, o.end_y_m});
  out->risk = mc.risk;
  if (options.no_return_samples > 0 && !options.control.stopRequested()) {
    RiskNoReturnOptions n;
    n.samples = options.no_return_samples;
    n.seed = mc.seed;
    n.stream = SampleStream::Evaluation;
    n.risk = mc.risk;
    n.threads = mc.threads;
    out->no_return_at_risk = pointOfNoReturnAtRisk(nominal, *settings, route, n);
    out->no_return_samples = n.samples;
  }
  return out;
}

}  // namespace pdm::station
