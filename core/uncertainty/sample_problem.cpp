// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/sample_problem.h"

#include <algorithm>
#include <cmath>

#include "mission/ziggurat_normal.h"
#include "sim/state_indices.h"

namespace pdm {

std::shared_ptr<const DisturbancePath> makeDisturbancePath(const UncertaintySettings& u, double origin_s,
                                                           std::uint64_t seed, SampleStream stream,
                                                           std::uint64_t index) {
  const bool gusts = u.wind.gust_sigma_mps > 0.0;
  const double soc_sigma = u.process_noise.soc_per_sqrt_s, temp_sigma = u.process_noise.temp_c_per_sqrt_s;
  const bool noise = soc_sigma > 0.0 || temp_sigma > 0.0;
  if (!gusts && !noise) return nullptr;
  // Ornstein-Uhlenbeck on each component, discretised exactly on the 1 s cell: g_k = a g_{k-1} + s z_k with
  // a = exp(-dt / tau) and s = sigma sqrt(1 - a^2), started in its stationary law (g_0 = sigma z_0).
  const double a = std::exp(-DisturbancePath::kCell_s / u.wind.gust_time_constant_s);
  const double gust_sigma = u.wind.gust_sigma_mps;
  const double innovation = gust_sigma * std::sqrt(1.0 - a * a);
  const std::uint64_t gust_key = pathKey(seed, stream, index, static_cast<std::uint64_t>(SampleSource::Gust));
  const std::uint64_t noise_key =
      pathKey(seed, stream, index, static_cast<std::uint64_t>(SampleSource::ProcessNoise));
  // The cells' normals by the ziggurat: a flight draws six per second of it (mission/ziggurat_normal.h).
  auto cell = [=](std::size_t k, const DisturbanceCell* prev) {
    DisturbanceCell c;
    if (gusts) {
      SeededRandom rng = cellRandom(gust_key, k);
      const double ze = zigguratNormal(rng), zn = zigguratNormal(rng);
      c.gust = prev ? WindVector{a * prev->gust.east_mps + innovation * ze,
                                 a * prev->gust.north_mps + innovation * zn}
                    : WindVector{gust_sigma * ze, gust_sigma * zn};
    }
    if (noise) {
      // A random walk of intensity sigma per sqrt(s): its increment over one 1 s cell is sigma z, i.e. a
      // constant rate of sigma z per second over the cell (ProgPy adds dt N(0, sigma) per step instead).
      SeededRandom rng = cellRandom(noise_key, k);
      const double dt = DisturbancePath::kCell_s;
      const double scale = 1.0 / std::sqrt(dt);
      if (soc_sigma > 0.0) c.soc_rate_per_s = soc_sigma * scale * zigguratNormal(rng);
      if (temp_sigma > 0.0) {
        c.battery_temp_rate_kps = temp_sigma * scale * zigguratNormal(rng);
        c.motor1_temp_rate_kps = temp_sigma * scale * zigguratNormal(rng);
        c.motor2_temp_rate_kps = temp_sigma * scale * zigguratNormal(rng);
      }
    }
    return c;
  };
  auto generator = [cell](std::size_t first, std::size_t count, const DisturbanceCell* prev,
                          DisturbanceCell* out) {
    for (std::size_t j = 0; j < count; ++j) out[j] = cell(first + j, j == 0 ? prev : &out[j - 1]);
  };
  return std::make_shared<const DisturbancePath>(origin_s, gusts, noise, generator);
}

VehicleParams sampleVehicle(VehicleParams v, double capacity_scale, double resistance_scale,
                            double ambient_c) {
  v.ambient_temp_c = ambient_c;
  if (v.fittedCell()) {  // no LiPo scales to compensate through: the health factors carry the draw
    v.capacity_fraction *= capacity_scale;
    v.resistance_factor *= resistance_scale;
    return v;
  }
  if (capacity_scale != 1.0) {
    v.pack_charge_c *= capacity_scale;
    v.resistance_scale *= capacity_scale;
    v.capacitance_scale /= capacity_scale;
  }
  if (resistance_scale != 1.0) v.resistance_scale *= resistance_scale;
  return v;
}

std::shared_ptr<const ReplanningProblem> makeSampleProblem(const ReplanningProblem& nominal,
                                                           const SampleDraw& d,
                                                           std::shared_ptr<const DisturbancePath> path) {
  auto p = std::make_shared<ReplanningProblem>();
  p->scenario = nominal.scenario;
  p->sim_options = nominal.sim_options;
  p->sim_options.wind = WindVector::fromForecast(d.wind.speed_mps, d.wind.from_deg);
  p->fault_occurred = nominal.fault_occurred;
  p->fault_time_s = nominal.fault_time_s;
  p->initial_failure = nominal.initial_failure;
  p->candidates = nominal.candidates;
  p->home_id = nominal.home_id;
  p->terminals = nominal.terminals;
  p->places = nominal.places;
  p->disturbance = std::move(path);

  const VehicleParams v =
      sampleVehicle(nominal.model->params(), d.capacity_scale, d.resistance_scale, d.ambient_c);
  p->model =
      std::make_shared<const VehicleModel>(v, nominal.sim_options.home_alt_amsl_m, d.heat_transfer_scale);

  p->timed_faults = nominal.timed_faults;
  for (TimedFault& f : p->timed_faults) {
    if (f.descriptor < 0) continue;
    const auto i = static_cast<std::size_t>(f.descriptor);
    if (i < d.fault_efficiency.size()) f.efficiency = d.fault_efficiency[i];
    if (i < d.fault_growth_per_min.size()) f.growth_per_s = d.fault_growth_per_min[i] / 60.0;
  }

  // The start: the forecast state with the sample's battery (the same charge drawn) and belief offsets.
  VehicleState s = nominal.start;
  const BatteryParams& pn = nominal.model->battery().params();
  const BatteryParams& ps = p->model->battery().params();
  if (d.capacity_scale != 1.0 || d.soc_offset != 0.0) {
    const double drawn = pn.qMax - s.battery.q_b;
    const double soc = std::clamp(1.0 - drawn / ps.CMax + d.soc_offset, 1e-3, 1.0);
    s.battery.q_b = ps.qMax - (1.0 - soc) * ps.CMax;
  }
  s.battery.temp_k += d.battery_temp_offset_k;
  s.motor1_temp_k += d.motor1_temp_offset_k;
  s.motor2_temp_k += d.motor2_temp_offset_k;
  if (std::any_of(p->timed_faults.begin(), p->timed_faults.end(),
                  [&](const TimedFault& f) { return f.onset_s <= s.t_s + 1e-9; }))
    s.drive = driveAt(p->timed_faults, v, s.t_s);
  s.max_motor_temp_k = std::max(nominal.start.max_motor_temp_k, std::max(s.motor1_temp_k, s.motor2_temp_k));
  s.min_margin = marginIndex(*p->model, s);
  p->start = std::move(s);
  return p;
}

std::shared_ptr<const ReplanningProblem> takeOffProblem(const ReplanningProblem& nominal) {
  auto p = std::make_shared<ReplanningProblem>(nominal);
  const Scenario& sc = nominal.scenario;
  const Waypoint& home = nominal.waypoint(nominal.home_id);
  const int first_id = sc.initial_route.size() > 1 ? sc.initial_route[1] : nominal.home_id;
  const Waypoint* first = sc.findWaypoint(first_id);
  Simulator sim(nominal.model, nominal.sim_options);
  p->start = sim.missionStart(home, first ? *first : home);
  p->sim_options.fence_from_s = 0.0;  // planning before take-off: the fence holds from take-off
  p->fault_occurred = false;
  p->fault_time_s = 0.0;
  p->pre_fault = {};
  p->candidates.clear();
  for (const Waypoint& w : sc.waypoints)
    if (w.id != p->home_id) p->candidates.push_back(w.id);
  return p;
}

}  // namespace pdm
