// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/belief_problem.h"

#include <algorithm>

#include "sim/state_indices.h"
#include "uncertainty/sample_drawer.h"
#include "uncertainty/sample_problem.h"

namespace pdm {
namespace {

TimedFault diagnosedFault(const KnownFault& f, double efficiency, double magnitude) {
  TimedFault t;
  t.onset_s = f.diagnosis.onset_estimate_s;
  t.motor = f.diagnosis.motor;
  t.efficiency = efficiency;
  t.magnitude = magnitude;
  t.growth_per_s = std::max(0.0, f.growth_per_min) / 60.0;
  t.descriptor = -1;  // not a scenario fault: the uncertainty draws leave it alone
  return t;
}

// The start at `nav` with a battery and temperatures, the drive of `faults` and the margin counted from here.
VehicleState startAt(const VehicleState& nav, const VehicleModel& model, const BatteryState& battery,
                     double motor1_k, double motor2_k, const std::vector<TimedFault>& faults) {
  VehicleState s = nav;
  s.battery = battery;
  s.motor1_temp_k = motor1_k;
  s.motor2_temp_k = motor2_k;
  s.max_motor_temp_k = std::max({nav.max_motor_temp_k, motor1_k, motor2_k});
  s.drive = driveAt(faults, model.params(), s.t_s);
  s.min_margin = marginIndex(model, s);
  return s;
}

}  // namespace

std::shared_ptr<const ReplanningProblem> beliefNominalProblem(const ReplanningProblem& base,
                                                              const VehicleState& nav,
                                                              const BeliefFilter& belief,
                                                              const std::optional<KnownFault>& fault) {
  auto p = std::make_shared<ReplanningProblem>(base);
  p->pre_fault = {};
  p->disturbance = nullptr;
  p->chance = nullptr;
  const auto& parts = belief.particles();
  const auto& w = belief.weights();
  BatteryState b{};
  double m1 = 0.0, m2 = 0.0, eff = 0.0, mag = 0.0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    b.q_b += w[i] * parts[i].battery.q_b;
    b.q_cp += w[i] * parts[i].battery.q_cp;
    b.q_cs += w[i] * parts[i].battery.q_cs;
    b.temp_k += w[i] * parts[i].battery.temp_k;
    m1 += w[i] * parts[i].motor1_temp_k;
    m2 += w[i] * parts[i].motor2_temp_k;
    eff += w[i] * parts[i].efficiency;
    mag += w[i] * parts[i].magnitude;
  }
  p->timed_faults.clear();
  if (fault) p->timed_faults.push_back(diagnosedFault(*fault, eff, mag));
  p->start = startAt(nav, *p->model, b, m1, m2, p->timed_faults);
  // The fence holds from this replanning on at the latest (docs/formats.md, "Geofences and rally points").
  p->sim_options.fence_from_s = std::min(p->sim_options.fence_from_s, p->start.t_s);
  p->fault_occurred = fault.has_value();
  p->fault_time_s = nav.t_s;
  p->candidates.clear();
  for (const Waypoint& wp : p->scenario.waypoints)
    if (wp.id != p->home_id && !p->start.hasVisited(wp.id)) p->candidates.push_back(wp.id);
  return p;
}

std::shared_ptr<const ReplanningProblem> beliefSampleProblem(const ReplanningProblem& nominal,
                                                             const UncertaintySettings& u,
                                                             const BeliefParticle& part, std::uint64_t seed,
                                                             SampleStream stream, std::uint64_t index) {
  auto p = std::make_shared<ReplanningProblem>(nominal);
  // The wind is the one source the filter does not estimate: drawn as any sample's.
  const SampleDrawer drawer(nominal, u);
  const SampleDraw d = drawer.draw(seed, stream, index);
  p->sim_options.wind = WindVector::fromForecast(d.wind.speed_mps, d.wind.from_deg);
  p->disturbance = makeDisturbancePath(u, nominal.start.t_s, seed, stream, index);
  p->model = part.model;
  p->chance = nullptr;
  for (TimedFault& f : p->timed_faults) {
    f.efficiency = part.efficiency;
    f.magnitude = part.magnitude;
    f.growth_per_s = part.growth_per_s;
  }
  p->start = startAt(nominal.start, *p->model, part.battery, part.motor1_temp_k, part.motor2_temp_k,
                     p->timed_faults);
  return p;
}

}  // namespace pdm
