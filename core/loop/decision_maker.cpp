// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/decision_maker.h"

#include <cstring>
#include <optional>
#include <stdexcept>

#include "mission/route_evaluator.h"
#include "pdm/error.h"
#include "planning/plan_service.h"
#include "uncertainty/chance_constrained_problem.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "uncertainty/sample_streams.h"

namespace pdm {
namespace {

// Source keys of the seeds derived per decision and per band from the flight's seed.
constexpr std::uint64_t kDecisionSeedSource = 0x444d;  // "DM"
constexpr std::uint64_t kBandSeedSource = 0x4241;      // "BA"

std::uint64_t derivedSeed(std::uint64_t seed, std::uint64_t source, int n) {
  return cellRandom(seed, SampleStream::Planning, 0, source, static_cast<std::uint64_t>(n)).next();
}

// The exact bytes of a band's inputs beyond the DM world (BandCache's contract): equal keys, equal bands.
class BandKeyWriter {
 public:
  void add(double v) { addBits(&v, sizeof v); }
  void add(std::uint64_t v) { addBits(&v, sizeof v); }
  void add(int v) { add(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  void add(const std::vector<int>& ids) {
    add(static_cast<std::uint64_t>(ids.size()));
    for (int id : ids) add(id);
  }
  void add(const BatteryState& b) {
    for (double v : {b.q_b, b.q_cp, b.q_cs, b.temp_k}) add(v);
  }
  void add(const VehicleState& s) {
    for (double v : {s.t_s, s.x_m, s.y_m, s.z_m, s.heading_rad, s.airspeed_mps}) add(v);
    add(s.battery);
    for (double v :
         {s.motor1_temp_k, s.motor2_temp_k, s.drive.efficiency, s.drive.motor1_share, s.drive.motor2_share,
          s.drive.power_capacity, s.reward, s.max_motor_temp_k, s.min_margin})
      add(v);
    add(s.visited);
    add(s.last_waypoint_id);
  }
  void add(const BeliefParticle& p) {
    add(p.battery);
    for (double v :
         {p.motor1_temp_k, p.motor2_temp_k, p.params.capacity_scale, p.params.resistance_scale,
          p.params.heat_transfer_scale, p.params.ambient_c, p.magnitude, p.efficiency, p.growth_per_s})
      add(v);
    add(static_cast<std::uint64_t>(p.origin));  // with the flight's seed it fixes the particle's model
  }
  [[nodiscard]] std::string text() && { return std::move(bytes_); }

 private:
  void addBits(const void* v, std::size_t n) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + n);
    std::memcpy(bytes_.data() + at, v, n);
  }
  std::string bytes_;
};

std::string bandKey(const DecisionMakerOptions& o, int band, const std::vector<int>& route,
                    const ReplanningProblem& nominal, const std::vector<BeliefParticle>& particles) {
  BandKeyWriter k;
  k.add(o.seed);
  k.add(band);
  k.add(o.band_samples);
  for (double v : {o.band_dt_s, o.risk, o.dm.deviation_band[0], o.dm.deviation_band[1]}) k.add(v);
  k.add(route);
  k.add(nominal.start);
  for (const TimedFault& f : nominal.timed_faults) {
    for (double v : {f.onset_s, f.efficiency, f.magnitude, f.growth_per_s}) k.add(v);
    k.add(f.motor);
    k.add(f.descriptor);
  }
  k.add(nominal.fault_occurred ? 1 : 0);
  for (double v : {nominal.fault_time_s, nominal.sim_options.fence_from_s}) k.add(v);
  k.add(nominal.candidates);
  for (const BeliefParticle& p : particles) k.add(p);
  return std::move(k).text();
}

}  // namespace

DecisionMaker::DecisionMaker(std::shared_ptr<const ReplanningProblem> base, DecisionMakerOptions options)
    : base_(std::move(base)), options_(std::move(options)), trigger_(options_.dm) {
  if (!options_.valid())
    throw ConfigurationError("decision maker: risk in (0, 1), samples >= 1, threads >= 1",
                             "DecisionMakerOptions");
  const PlannerRegistry registry = makePlannerRegistry();
  options_.planner = resolvePlanner(registry, options_.planner);  // ConfigurationError for an unknown one
  if (options_.params.specs().empty()) options_.params = registry.paramsFor(options_.planner);
}

std::uint64_t DecisionMaker::decisionSeed() const {
  return derivedSeed(options_.seed, kDecisionSeedSource, decisions_);
}

void DecisionMaker::storeBand(const std::vector<int>& route, const VehicleState& nav,
                              const BeliefFilter& belief, const std::optional<KnownFault>& fault) {
  if (!options_.bands) return;
  const auto nominal = beliefNominalProblem(*base_, nav, belief, fault);
  const int band = bands_++;
  const std::uint64_t seed = derivedSeed(options_.seed, kBandSeedSource, band);
  const auto particles = belief.draw(options_.band_samples, 1 + static_cast<std::uint64_t>(bands_));
  const auto compute = [&]() -> BandCache::Curves {
    // The band's samples fly with the planning numerics too: recorded at band_dt_s on the interpolant,
    // each within the integrators' tolerance of CVODE's (tests/core/uncertainty/planning_numerics_test.cpp).
    const auto numerics = withPlanningNumerics(*nominal);
    std::vector<std::shared_ptr<const ReplanningProblem>> samples;
    samples.reserve(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i)
      samples.push_back(beliefSampleProblem(*numerics, options_.uncertainty, particles[i], seed,
                                            SampleStream::Evaluation, i));
    MonteCarloOptions o;
    o.samples = static_cast<int>(samples.size());
    o.seed = seed;
    o.stream = SampleStream::Evaluation;
    o.threads = options_.threads;
    o.risk = options_.risk;
    o.curves = true;
    o.curve_dt_s = options_.band_dt_s;
    o.band_quantiles = {options_.dm.deviation_band[0], options_.dm.deviation_band[1]};
    o.sample = [&samples](std::size_t i) { return samples[i]; };
    MonteCarloResult r = predictMonteCarlo(nominal, options_.uncertainty, route, o);
    return r.curves ? std::make_shared<const BandedCurves>(std::move(*r.curves)) : nullptr;
  };
  const BandCache::Curves curves = band == 0 && options_.first_band_cache
                                       ? options_.first_band_cache->getOrCompute(
                                             bandKey(options_, band, route, *nominal, particles), compute)
                                       : compute();
  if (curves) {
    trigger_.setBand(*curves);
    last_band_ = curves;
  }
}

Decision DecisionMaker::replan(ReplanReason reason, const VehicleState& nav, const BeliefFilter& belief,
                               const std::optional<KnownFault>& fault) {
  Decision d;
  d.t_s = nav.t_s;
  d.reason = reason;
  d.belief = belief.summary();
  const auto nominal = beliefNominalProblem(*base_, nav, belief, fault);
  const std::uint64_t seed = decisionSeed();
  const auto particles = belief.draw(options_.samples, 0);
  // The planning samples fly with the planning numerics (RODAS3, steps up to 20 s: docs/uncertainty.md
  // section 5), as `pdm plan`'s risk-aware samples do; the nominal problem keeps CVODE's.
  const auto planning = withPlanningNumerics(*nominal);
  auto chance = std::make_shared<ChanceConstraint>();
  for (std::size_t i = 0; i < particles.size(); ++i)
    chance->samples.push_back(
        beliefSampleProblem(*planning, options_.uncertainty, particles[i], seed, SampleStream::Planning, i));
  chance->risk = options_.risk;
  chance->allowed = UncertaintySettings::allowedFailures(options_.risk, options_.samples);
  chance->seed = seed;
  chance->threads = options_.threads;
  ++decisions_;

  // The core's planning service (planning/plan_service.h) on the belief's samples.
  PlanServiceRequest request;
  request.problem = nominal;
  request.planner = options_.planner;
  request.params = options_.params;
  request.stop = options_.stop;
  if (options_.max_calls > 0) request.max_calls = options_.max_calls;
  request.uncertainty = options_.uncertainty;
  if (options_.risk_aware) request.chance_samples = chance;
  const PlanResult r = runPlan(request).result;
  d.status = r.status;
  d.samples = options_.risk_aware ? options_.samples : 1;
  d.allowed = options_.risk_aware ? chance->allowed : 0;
  d.calls = r.counters.calls;
  d.planner_wall_s = r.wall_s;
  d.has_solution = r.has_solution;
  if (r.has_solution) {
    d.route = r.best_route;
    d.predicted_reward = r.best_reward;
    d.failures = r.best.failures;
  } else {
    // No route meets the risk: the least bad choice a pilot has is the direct way to the landing site that
    // the nominal prediction gives the best chance, home or a rally point (the one it reaches, else the one
    // it fails latest on the way to).
    d.route = {base_->home_id};
    if (nominal->terminals.size() > 1) {
      RouteEvaluator direct(nominal);
      std::optional<Evaluation> best;
      for (int t : nominal->terminals) {
        Evaluation e = direct.evaluate({t});
        const bool better =
            !best || (e.feasible && !best->feasible) ||
            (e.feasible == best->feasible &&
             (e.feasible ? e.reward > best->reward : e.failure_time_s > best->failure_time_s));
        if (better) {
          best = e;
          d.route = {t};
        }
      }
    }
  }
  storeBand(d.route, nav, belief, fault);
  return d;
}

}  // namespace pdm
