// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/truth_vehicle.h"

#include <limits>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mission/mission_flight.h"
#include "pdm/error.h"
#include "uncertainty/sample_drawer.h"
#include "uncertainty/sample_problem.h"

namespace pdm {
namespace {

constexpr double kTimeEps = 1e-9;
// A recorded sample is on the telemetry grid when its time is within this of k dt (the simulator stops
// the integrator exactly there; anything else is a segment end or an event).
constexpr double kGridEps = 1e-6;

// The truth's hidden values: the truth-stream draw, with the fault schedule as the scenario writes it and
// the `truth` block's fixed values.
SampleDraw truthDraw(const Scenario& sc, const ReplanningProblem& takeoff, std::uint64_t seed) {
  const SampleDrawer drawer(takeoff, sc.uncertainty.value_or(UncertaintySettings{}));
  SampleDraw d = drawer.draw(seed, SampleStream::Truth, 0);
  for (std::size_t i = 0; i < sc.faults.size(); ++i) {
    d.fault_efficiency[i] = sc.faults[i].efficiency;
    d.fault_growth_per_min[i] = sc.faults[i].growth_per_min;
  }
  if (sc.truth) {
    if (sc.truth->capacity_rel) d.capacity_scale = 1.0 + *sc.truth->capacity_rel;
    if (sc.truth->resistance_rel) d.resistance_scale = 1.0 + *sc.truth->resistance_rel;
    if (sc.truth->heat_transfer_rel) d.heat_transfer_scale = 1.0 + *sc.truth->heat_transfer_rel;
  }
  return d;
}

}  // namespace

TruthVehicle::TruthVehicle(const Scenario& scenario, std::uint64_t seed, double rate_hz)
    : dt_s_(1.0 / rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw ConfigurationError("truth vehicle: rate_hz must be > 0", "/sensors/rate_hz");
  const auto nominal = buildReplanningProblem(scenario);
  const auto takeoff = takeOffProblem(*nominal);
  draw_ = truthDraw(scenario, *takeoff, seed);
  const UncertaintySettings u = scenario.uncertainty.value_or(UncertaintySettings{});
  auto path = makeDisturbancePath(u, 0.0, seed, SampleStream::Truth, 0);
  auto truth = std::make_shared<ReplanningProblem>(*makeSampleProblem(*takeoff, draw_, path));
  // Leg onsets happen at a fraction of the leg's flight time: resolve them on the truth's own flight of the
  // initial route (its wind), whatever route the decision maker commands later.
  {
    Simulator resolve(truth->model, truth->sim_options);
    resolve.setDisturbance(path);
    (void)flyInitialRoute(resolve, scenario, false);
    truth->timed_faults = resolve.timedFaults();
  }
  // The initial route is flown as planned; the fence holds from the first route the decision maker
  // commands on (the replanning point, docs/formats.md "Geofences and rally points").
  truth->sim_options.fence_from_s = std::numeric_limits<double>::infinity();
  problem_ = truth;
  sim_ = problem_->makeSimulator(dt_s_);
  leg_start_ = problem_->start;
  visited_ = leg_start_.visited;
  reward_ = leg_start_.reward;
  route_.assign(scenario.initial_route.begin() + (scenario.initial_route.empty() ? 0 : 1),
                scenario.initial_route.end());
  if (route_.empty()) route_ = {problem_->home_id};
}

TruthSample TruthVehicle::truthSample(const TrajectorySample& s, long index) const {
  TruthSample t;
  t.index = index;
  t.state = s;
  t.drive = driveAt(problem_->timed_faults, problem_->model->params(), s.t_s);
  // The faults in force compose (sim/timed_fault.h): the largest magnitude, the lowest efficiency.
  for (const TimedFault& f : problem_->timed_faults) {
    if (f.onset_s > s.t_s + kTimeEps) continue;
    t.fault_magnitude = std::max(t.fault_magnitude, f.magnitudeAt(s.t_s));
    t.fault_efficiency = t.fault_efficiency > 0.0 ? std::min(t.fault_efficiency, f.efficiency) : f.efficiency;
  }
  return t;
}

void TruthVehicle::startLeg() {
  leg_record_ = {};
  sample_cursor_ = 0;
  event_cursor_ = 0;
  leg_active_ = true;
  const Waypoint* target = problem_->findPlace(route_.front());
  if (!target) {
    leg_outcome_ = {};
    leg_outcome_.failure = FailureReason::NotHome;
    leg_outcome_.failure_time_s = leg_start_.t_s;
    leg_outcome_.end = leg_start_;
    return;
  }
  leg_outcome_ = sim_->flyLeg(leg_start_, *target, &leg_record_);
}

VehicleState TruthVehicle::stateAt(double t_s) {
  if (!leg_active_ || t_s - leg_start_.t_s < kTimeEps) return leg_start_;
  const Waypoint* target = problem_->findPlace(route_.front());
  if (!target) return leg_start_;
  // Re-fly the leg's beginning with the same output grid, so the integrator stops where the recorded flight
  // stopped and the state is the one that flight passed through.
  Trajectory scratch;
  return sim_->flyLegFor(leg_start_, *target, t_s - leg_start_.t_s, &scratch).end;
}

void TruthVehicle::advanceTo(double t_s, std::vector<TruthSample>& samples, std::vector<TruthEvent>& events) {
  while (!ended_) {
    if (!leg_active_) startLeg();
    const double leg_end = leg_outcome_.ok() ? leg_outcome_.end.t_s : leg_outcome_.failure_time_s;
    const double until = std::min(t_s, leg_end);
    const auto& rec = leg_record_.samples;
    for (; sample_cursor_ < rec.size() && rec[sample_cursor_].t_s <= until + kTimeEps; ++sample_cursor_) {
      const double k = std::round(rec[sample_cursor_].t_s / dt_s_);
      const auto index = static_cast<long>(k);
      if (std::abs(rec[sample_cursor_].t_s - k * dt_s_) < kGridEps && index > last_index_) {
        samples.push_back(truthSample(rec[sample_cursor_], index));
        last_index_ = index;
      }
    }
    const auto& ev = leg_record_.events;
    for (; event_cursor_ < ev.size() && ev[event_cursor_].t_s <= until + kTimeEps; ++event_cursor_) {
      const TrajectoryEvent& e = ev[event_cursor_];
      TruthEvent out;
      out.t_s = e.t_s;
      out.id = e.id;
      if (e.type == TrajectoryEvent::Type::FaultOnset) {
        out.type = TruthEvent::Type::FaultOnset;
        for (const TimedFault& f : problem_->timed_faults)
          if (std::abs(f.onset_s - e.t_s) < kTimeEps && f.motor == e.id) {
            out.efficiency = f.efficiency;
            out.magnitude = f.magnitude;
            out.growth_per_min = f.growth_per_s * 60.0;
          }
      } else if (e.type == TrajectoryEvent::Type::WaypointReached) {
        out.type = TruthEvent::Type::WaypointReached;
      } else {
        continue;  // the failure is reported below, once
      }
      events.push_back(out);
    }
    if (leg_end > t_s + kTimeEps) {
      time_ = std::max(time_, t_s);
      return;
    }
    time_ = leg_end;
    if (!leg_outcome_.ok()) {
      ended_ = true;
      failure_ = leg_outcome_.failure;
      events.push_back({TruthEvent::Type::Failure, leg_end, route_.front(), failure_});
      return;
    }
    leg_start_ = leg_outcome_.end;
    visited_ = leg_start_.visited;
    reward_ = leg_start_.reward;
    leg_active_ = false;
    const int reached = route_.front();
    route_.erase(route_.begin());
    if (route_.empty() || (reached != problem_->home_id && problem_->isTerminal(reached))) {
      ended_ = true;
      if (problem_->isTerminal(reached)) {
        landed_at_ = reached;
        events.push_back({TruthEvent::Type::Landed, leg_end, reached});
      } else {
        failure_ = FailureReason::NotHome;
        events.push_back({TruthEvent::Type::Failure, leg_end, 0, failure_});
      }
      return;
    }
  }
}

void TruthVehicle::command(const std::vector<int>& route) {
  if (ended_ || route.empty()) return;
  if (leg_active_ && route.front() == route_.front()) {
    route_ = route;
    return;
  }
  leg_start_ = stateAt(time_);
  route_ = route;
  leg_active_ = false;
  sim_->setFenceFrom(std::min(sim_->options().fence_from_s, time_));
}

}  // namespace pdm
