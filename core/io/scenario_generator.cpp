// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/scenario_generator.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/bundled_vehicles.h"
#include "mission/seeded_random.h"
#include "pdm/error.h"

namespace pdm {
namespace {

constexpr int kPlacementTries = 200;

double roundTo(double v, double step) {
  return std::round(v / step) * step;
}

long wholeIn(SeededRandom& rng, double lo, double hi) {
  return rng.uniformInt(static_cast<long>(std::ceil(lo)), static_cast<long>(std::floor(hi)));
}

}  // namespace

std::optional<std::string> GeneratorOptions::problem() const {
  if (waypoints < kMinWaypoints || waypoints > kMaxWaypoints)
    return "waypoints must be in [" + std::to_string(kMinWaypoints) + ", " + std::to_string(kMaxWaypoints) +
           "], got " + std::to_string(waypoints);
  if (!(half_extent_m > 0.0) || !(z_max_m >= z_min_m) || !(min_separation_m >= 0.0))
    return std::string("the box must have a positive extent and z_max_m >= z_min_m");
  if (std::ceil(airspeed_min_mps) > std::floor(airspeed_max_mps) ||
      std::ceil(bank_min_deg) > std::floor(bank_max_deg) || std::ceil(reward_min) > std::floor(reward_max) ||
      reward_min < 0.0)
    return std::string("airspeed, bank and reward ranges must each contain a whole number (rewards >= 0)");
  if (!(fault_fraction >= 0.0 && fault_fraction <= 1.0))
    return std::string("fault_fraction must be in [0, 1]");
  return std::nullopt;
}

Scenario generateScenario(const GeneratorOptions& o) {
  if (const auto why = o.problem())
    throw ConfigurationError("scenario generator: " + *why, "GeneratorOptions");
  const auto vehicle = bundledVehicle("edge540");
  if (!vehicle) throw std::runtime_error("scenario generator: the bundled vehicle edge540 does not load");

  Scenario s;
  const std::string n = std::to_string(o.waypoints), seed = std::to_string(o.seed);
  // The name repeats the command that writes the file (the default box is left out).
  std::string command = "pdm generate --waypoints " + n + " --seed " + seed;
  if (o.half_extent_m != GeneratorOptions().half_extent_m) {
    char extent[32];
    std::snprintf(extent, sizeof extent, "%g", o.half_extent_m);
    command += std::string(" --extent ") + extent;
  }
  if (o.healthy) command += " --healthy";
  s.name = "Random, " + n + " waypoints, seed " + seed + (o.healthy ? ", no fault" : "") + " (" + command + ")";
  s.vehicle_ref = "edge540";
  s.vehicle = *vehicle;
  s.simulation.seed = o.seed;

  SeededRandom rng(o.seed);
  // The constraints and reward of every waypoint, home included (Table 1 gives home its own).
  auto constraints = [&](Waypoint& w) {
    w.airspeed_mps = static_cast<double>(wholeIn(rng, o.airspeed_min_mps, o.airspeed_max_mps));
    w.bank_deg = static_cast<double>(wholeIn(rng, o.bank_min_deg, o.bank_max_deg));
    w.reward = static_cast<double>(wholeIn(rng, o.reward_min, o.reward_max));
  };
  Waypoint home;
  home.id = 1;
  home.name = "Home";
  constraints(home);
  s.waypoints.push_back(home);

  for (int id = 2; id <= o.waypoints; ++id) {
    Waypoint w;
    w.id = id;
    // Rejection sampling keeps waypoints apart (as in Table 1) without looping forever in a crowded box:
    // after the last try the farthest-apart candidate seen is kept.
    double best_gap = -1.0;
    for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
      const double x = roundTo(rng.uniform(-o.half_extent_m, o.half_extent_m), 10.0);
      const double y = roundTo(rng.uniform(-o.half_extent_m, o.half_extent_m), 10.0);
      double gap = INFINITY;
      for (const Waypoint& other : s.waypoints) gap = std::min(gap, std::hypot(x - other.x_m, y - other.y_m));
      if (gap > best_gap) {
        best_gap = gap;
        w.x_m = x;
        w.y_m = y;
      }
      if (gap >= o.min_separation_m) break;
    }
    w.z_m = roundTo(rng.uniform(o.z_min_m, o.z_max_m), 10.0);
    constraints(w);
    s.waypoints.push_back(w);
  }

  for (int id = 1; id <= o.waypoints; ++id) s.initial_route.push_back(id);
  s.initial_route.push_back(1);
  if (o.healthy) return s;
  MotorFault fault;
  fault.motor = 2;
  fault.efficiency = 0.4;
  fault.onset.leg_from = 2;
  fault.onset.leg_to = o.waypoints >= 3 ? 3 : 1;
  fault.onset.fraction = o.fault_fraction;
  s.faults.push_back(fault);
  return s;
}

}  // namespace pdm
