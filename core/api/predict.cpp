// SPDX-License-Identifier: GPL-3.0-or-later
// pdm::api::predict: one route of `pdm predict` (app/cli/predict_command.cpp), Monte Carlo or unscented.
#include "pdm/predict.h"

#include "api/api_support.h"
#include "api/scenario_data.h"
#include "pdm/error.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "uncertainty/risk_point_of_no_return.h"
#include "uncertainty/sample_problem.h"
#include "uncertainty/unscented_predictor.h"

namespace pdm::api {
namespace {

api::Summary publicSummary(const pdm::Summary& s) {
  return {s.mean, s.p5, s.p25, s.p50, s.p75, s.p95};
}

// The columns of `predict --csv` (app/cli/prediction_json.cpp).
Table curvesTable(const BandedCurves& c) {
  Table out;
  out.names.push_back("t_s");
  out.columns.push_back(c.t_s);
  for (std::size_t q = 0; q < kBandQuantities; ++q) {
    const std::string name(bandQuantityName(static_cast<BandQuantity>(q)));
    const Band& b = c.bands[q];
    for (const auto& [suffix, values] :
         {std::pair{"_p5", &b.p5}, {"_p50", &b.p50}, {"_p95", &b.p95}, {"_mean", &b.mean}}) {
      out.names.push_back(name + suffix);
      out.columns.push_back(*values);
    }
  }
  out.names.push_back("alive_fraction");
  out.columns.push_back(c.alive_fraction);
  return out;
}

Prediction publicPrediction(const PredictionSummary& p) {
  Prediction out;
  out.method = std::string(predictionMethodName(p.method));
  out.samples = p.samples;
  out.seed = p.seed;
  out.risk = p.risk;
  out.failures = p.failures;
  out.allowed = p.allowed;
  out.p_failure = p.p_failure;
  out.p_failure_upper = p.p_failure_upper;
  out.failure_reasons = p.failure_reasons;
  out.reward = publicSummary(p.reward);
  out.reward_collected = publicSummary(p.reward_collected);
  out.soc_end = publicSummary(p.soc_end);
  out.max_motor_temp_c = publicSummary(p.max_motor_temp_c);
  out.duration_s = publicSummary(p.duration_s);
  out.energy_index_end = publicSummary(p.energy_index_end);
  out.health_index_end = publicSummary(p.health_index_end);
  out.margin = publicSummary(p.margin);
  if (p.failure_time_s) out.failure_time_s = publicSummary(*p.failure_time_s);
  out.wall_s = p.wall_s;
  out.threads = p.threads;
  out.within_risk = p.within_risk;
  return out;
}

}  // namespace

void PredictRequest::validate() const {
  (void)scenario.data();
  require(method == "mc" || method == "ut", "method", "must be mc or ut (found '" + method + "')");
  if (samples) require(*samples >= 1 && *samples <= 1000000, "samples", "must be in [1, 1000000]");
  if (risk) require(*risk > 0.0 && *risk < 1.0, "risk", "must be in (0, 1)");
  require(threads >= 0, "threads", "must be >= 0 (0: the machine's)");
  require(!no_return || method == "mc", "no_return", "needs method mc (it is a quantile over the samples)");
}

Prediction predict(const PredictRequest& req) {
  req.validate();
  const ScenarioData& data = req.scenario.data();
  const pdm::Scenario& scenario = data.scenario;
  if (scenario.kinematic)  // a point with a length budget (docs/formats.md): it can be planned, not flown
    throw ConfigurationError("the kinematic vehicle has no physics to fly or predict (plan it instead)",
                             "/vehicle");
  const UncertaintySettings settings = scenario.uncertainty.value_or(UncertaintySettings{});
  const int samples = req.samples.value_or(settings.samples);
  const double risk = req.risk.value_or(settings.risk);
  const std::uint64_t seed = req.seed.value_or(scenario.simulation.seed);
  const int threads = threadsOr(req.threads);
  std::shared_ptr<const ReplanningProblem> nominal = data.problem();
  std::vector<int> route = req.route;
  if (route.empty()) {  // the initial route, sampled from take-off
    nominal = takeOffProblem(*nominal);
    route.assign(scenario.initial_route.begin() + 1, scenario.initial_route.end());
  } else {
    checkRoute(scenario, route);
  }
  const StopBridge stop(req.stop);
  Prediction out;
  if (req.method == "mc") {
    MonteCarloOptions o;
    o.samples = samples;
    o.seed = seed;
    o.threads = threads;
    o.risk = risk;
    o.curves = req.curves;
    o.control = stop.control();
    MonteCarloResult r = predictMonteCarlo(nominal, settings, route, o);
    if (r.cancelled || stop.stopped()) throw Cancelled("the prediction was cancelled");
    out = publicPrediction(r.summary);
    if (r.curves) out.curves = curvesTable(*r.curves);
  } else {
    UnscentedOptions o;
    o.threads = threads;
    o.risk = risk;
    o.curves = req.curves;
    o.control = stop.control();
    UnscentedResult r = predictUnscented(nominal, settings, route, o);
    if (r.cancelled || stop.stopped()) throw Cancelled("the prediction was cancelled");
    r.summary.seed = seed;
    out = publicPrediction(r.summary);
    if (r.curves) out.curves = curvesTable(*r.curves);
  }
  if (req.no_return) {
    RiskNoReturnOptions o;
    o.samples = samples;
    o.seed = seed;
    o.risk = risk;
    o.threads = threads;
    out.point_of_no_return = publicNoReturn(pointOfNoReturnAtRisk(nominal, settings, route, o));
  }
  if (stop.stopped()) throw Cancelled("the prediction was cancelled");
  return out;
}

}  // namespace pdm::api
