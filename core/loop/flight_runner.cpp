// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/flight_runner.h"

#include <cmath>
#include <stdexcept>

#include "loop/sensor_model.h"
#include "loop/truth_vehicle.h"
#include "pdm/error.h"
#include "uncertainty/sample_problem.h"

namespace pdm {
namespace {

constexpr double kTimeEps = 1e-9;

struct PendingRoute {
  double t_s = 0.0;
  std::vector<int> route;
};

// The flight in progress: the truth and its observers, stepped on the telemetry grid.
class Flight {
 public:
  Flight(const Scenario& sc, std::uint64_t seed, const FlightOptions& o)
      : options_(o),
        sensors_(sc.sensors.value_or(SensorSettings{})),
        dm_settings_(sc.dm.value_or(DmSettings{})),
        prior_(sc.uncertainty.value_or(UncertaintySettings{})),
        dt_s_(1.0 / sensors_.rate_hz),
        truth_(sc, seed, sensors_.rate_hz),
        sensor_(sensors_, seed),
        base_(dmBase(sc)),
        filter_(*base_, prior_, sensors_, seed, o.filter),
        dx_(base_->model->params(), sensors_.current_sigma_a, o.dx),
        dm_(base_, dmOptions(o, seed)) {
    result_.seed = seed;
    result_.faults = truth_.faults();
  }

  FlightResult run() {
    long k = 0;
    std::vector<TruthSample> samples;
    std::vector<TruthEvent> events;
    while (!truth_.ended()) {
      if (options_.stop.stopRequested()) throw FlightCancelled();
      double next = static_cast<double>(k) * dt_s_;
      const bool grid = !(pending_ && pending_->t_s < next - kTimeEps);
      if (!grid) next = pending_->t_s;
      samples.clear();
      events.clear();
      truth_.advanceTo(next, samples, events);
      // Events and samples in time order; an event at a sample's time first (the sample sees its effect).
      std::size_t j = 0;
      for (const TruthSample& s : samples) {
        for (; j < events.size() && events[j].t_s <= s.state.t_s + kTimeEps; ++j)
          record(truthEvent(events[j]));
        observe(s);
      }
      for (; j < events.size(); ++j) record(truthEvent(events[j]));
      if (pending_ && !truth_.ended() && truth_.time() >= pending_->t_s - kTimeEps) {
        truth_.command(pending_->route);
        record(RouteCommandedEvent{truth_.time(), pending_->route});
        pending_.reset();
      }
      if (grid) ++k;
    }
    return finish();
  }

 private:
  void record(FlightEvent e) {
    if (options_.record_log) result_.events.push_back(std::move(e));
  }

  static FlightEvent truthEvent(const TruthEvent& e) {
    switch (e.type) {
      case TruthEvent::Type::FaultOnset:
        return FaultOnsetEvent{e.t_s, e.id, e.efficiency, e.magnitude, e.growth_per_min};
      case TruthEvent::Type::WaypointReached:
        return WaypointReachedEvent{e.t_s, e.id};
      case TruthEvent::Type::Landed:
        return LandedEvent{e.t_s, e.id};
      case TruthEvent::Type::Failure:
        break;
    }
    return FailureEvent{e.t_s, e.reason};
  }

  static std::shared_ptr<const ReplanningProblem> dmBase(const Scenario& sc) {
    // DM's world: the scenario without what only the truth knows.
    Scenario dm = sc;
    dm.faults.clear();
    dm.truth.reset();
    return takeOffProblem(*buildReplanningProblem(dm));
  }

  DecisionMakerOptions dmOptions(const FlightOptions& o, std::uint64_t seed) const {
    DecisionMakerOptions d = o.dm;
    d.seed = seed;
    d.dm = dm_settings_;
    d.uncertainty = prior_;
    d.band_dt_s = dt_s_;
    d.stop = o.stop;
    // The open loop never consults the trigger: its bands would be computed for nothing (every decision and
    // outcome is the same without them), unless they are recorded.
    if (o.open_loop && !o.record_bands) d.bands = false;
    return d;
  }

  [[nodiscard]] bool onsetBy(double t_s) const { return faultsBegunBy(t_s) > 0; }
  [[nodiscard]] int faultsBegunBy(double t_s) const {
    int n = 0;
    for (const TimedFault& f : result_.faults)
      if (f.onset_s <= t_s + kTimeEps) ++n;
    return n;
  }

  void observe(const TruthSample& s) {
    const TelemetrySample z = sensor_.measure(s);
    if (options_.record_telemetry) result_.telemetry.push_back(z);
    filter_.update(z);
    const BeliefSummary b = filter_.summary();
    soc_sq_ += (b.soc_mean - s.state.soc) * (b.soc_mean - s.state.soc);
    ++soc_n_;
    if (!band_stored_) {
      // The initial route is DM's first choice: its band lets the deviation trigger watch it too.
      dm_.storeBand(truth_.route(), truth_.navigation(), filter_, known_);
      band_stored_ = true;
      recordBand(z.t_s, truth_.route());
    }
    if (options_.open_loop) {
      if (!known_ && onsetBy(z.t_s)) knowExactly(z.t_s);
      return;
    }
    if (auto d = dx_.update(z)) {
      detect(*d, s);
      return;
    }
    const DeviationObservation o{z.t_s,    b.soc_mean,         b.motor1_temp_c,   b.motor2_temp_c,
                                 b.soc_sd, b.motor1_temp_sd_c, b.motor2_temp_sd_c};
    if (auto f = dm_.trigger().update(o, last_replan_s_)) {
      record(DeviationEvent{f->t_s, f->quantity, f->value, f->band_lo, f->band_hi, f->margin});
      decide(ReplanReason::Deviation, z.t_s);
    }
  }

  // A detection is true when more truth faults have begun by then than DX had truly found before it; the
  // first true one gives the delay, the isolation and the efficiency error. A further detection (the failed
  // motor lost more efficiency) replaces the known fault: faults of one motor compose to the lowest
  // efficiency (sim/timed_fault.h), so the latest estimate is the drive in force.
  void detect(const FaultDiagnosis& d, const TruthSample& s) {
    DetectionRecord r{d.t_s, d.motor, d.efficiency_estimate, faultsBegunBy(d.t_s) <= true_detections_};
    result_.detections.push_back(r);
    record(DetectionEvent{d.t_s, d.motor, d.onset_estimate_s, d.magnitude_estimate, d.efficiency_estimate,
                          d.statistic, r.false_alarm});
    if (r.false_alarm) {
      ++result_.false_alarms;
    } else if (++true_detections_ == 1) {
      result_.detection_delay_s = d.t_s - firstOnset();
      result_.isolated_correctly = s.drive.motor1_share < s.drive.motor2_share ? d.motor == 1 : d.motor == 2;
      if (s.fault_efficiency > 0.0) result_.efficiency_error = d.efficiency_estimate - s.fault_efficiency;
    }
    known_ = KnownFault{d, prior_.fault.growth_per_min_mean.value_or(0.0)};
    filter_.diagnose(d, known_->growth_per_min);
    decide(ReplanReason::FaultDetected, d.t_s);
  }

  [[nodiscard]] double firstOnset() const {
    double t = INFINITY;
    for (const TimedFault& f : result_.faults) t = std::min(t, f.onset_s);
    return t;
  }

  // The paper's setting: the fault as it really is, told to DM at its onset (the first sample after it).
  void knowExactly(double t_s) {
    const TimedFault* first = nullptr;
    for (const TimedFault& f : result_.faults)
      if (!first || f.onset_s < first->onset_s) first = &f;
    FaultDiagnosis d;
    d.t_s = t_s;
    d.motor = first->motor;
    d.onset_estimate_s = first->onset_s;
    d.magnitude_estimate = first->magnitude;
    d.efficiency_estimate = first->efficiency;
    known_ = KnownFault{d, first->growth_per_s * 60.0};
    filter_.diagnose(d, known_->growth_per_min, 0.0);
    decide(ReplanReason::FaultDetected, t_s);
  }

  void decide(ReplanReason reason, double t_s) {
    const Decision d = dm_.replan(reason, truth_.navigation(), filter_, known_);
    last_replan_s_ = t_s;
    const double latency = options_.latency_wall ? d.planner_wall_s : dm_settings_.latency_s;
    pending_ = PendingRoute{t_s + latency, d.route};
    result_.replans.push_back({d.t_s, d.reason, d.route, d.planner_wall_s});
    recordBand(d.t_s, d.route);
    record(ReplanEvent{d.t_s, d.reason, pending_->t_s, d.route, d.status, d.has_solution, d.predicted_reward,
                       d.failures, d.allowed, d.samples, d.belief});
  }

  void recordBand(double t_s, const std::vector<int>& route) {
    if (options_.record_bands && dm_.lastBand()) result_.bands.push_back({t_s, route, dm_.lastBand()});
  }

  FlightResult finish() {
    // Landing at a rally point is safe but earns no home reward: an outcome of its own
    // (docs/mission_loop.md).
    const bool at_home = truth_.landedAt() == 1;
    result_.outcome = truth_.landed() ? (at_home ? MissionOutcome::home() : MissionOutcome::rally())
                                      : MissionOutcome::failed(truth_.failure());
    result_.reward_collected = truth_.reward();
    result_.reward = truth_.landed() ? truth_.reward() : 0.0;
    result_.visited = truth_.visited();
    result_.duration_s = truth_.time();
    result_.soc_rmse = soc_n_ ? std::sqrt(soc_sq_ / soc_n_) : 0.0;
    return std::move(result_);
  }

  FlightOptions options_;
  SensorSettings sensors_;
  DmSettings dm_settings_;
  UncertaintySettings prior_;
  double dt_s_;
  TruthVehicle truth_;
  SensorModel sensor_;
  std::shared_ptr<const ReplanningProblem> base_;
  BeliefFilter filter_;
  FaultDetector dx_;
  DecisionMaker dm_;
  FlightResult result_;
  std::optional<PendingRoute> pending_;
  std::optional<KnownFault> known_;
  double last_replan_s_ = 0.0;
  bool band_stored_ = false;
  double soc_sq_ = 0.0;
  long soc_n_ = 0;
  int true_detections_ = 0;
};

}  // namespace

FlightResult flyMission(const Scenario& scenario, std::uint64_t seed, const FlightOptions& options) {
  const SensorSettings sensors = scenario.sensors.value_or(SensorSettings{});
  if (!(sensors.rate_hz > 0.0)) throw ConfigurationError("sensors.rate_hz must be > 0", "/sensors/rate_hz");
  Flight flight(scenario, seed, options);
  return flight.run();
}

}  // namespace pdm
