// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Scenarios with uncertainty for the tests: the paper's 10-waypoint mission with a mild version of the
// bundled preset (its fault's efficiency uncertain, the belief's SoC and temperatures, battery, cooling and
// a forecast wind uncertain), and the same with every sigma zero.
#include <memory>

#include "mission/replanning_problem.h"
#include "mission/scenario.h"
#include "support/test_scenarios.h"

namespace pdm::test {

inline UncertaintySettings mildUncertainty() {
  UncertaintySettings u;
  u.samples = 100;
  u.initial_state = {0.01, 1.0, 1.5};
  u.fault.efficiency_sigma = 0.03;
  u.battery = {0.02, 0.05};
  u.motor.heat_transfer_rel_sigma = 0.05;
  u.wind.speed_sigma_mps = 1.0;
  u.wind.direction_sigma_deg = 20.0;
  u.ambient.temp_sigma_c = 2.0;
  return u;
}

// The mild settings with gusts of 1 m/s (30 s time constant) and process noise (1e-4 SoC and 0.02 K per
// sqrt(s)): a sample whose integration restarts or samples at every 1 s cell.
inline UncertaintySettings roughUncertainty() {
  UncertaintySettings u = mildUncertainty();
  u.wind.gust_sigma_mps = 1.0;
  u.wind.gust_time_constant_s = 30.0;
  u.process_noise = {1e-4, 0.02};
  return u;
}

// `p` with the integrator's tolerances (relative, voltage, temperature) multiplied by `factor`: the tight
// reference the numerics tests hold the integrators against.
inline std::shared_ptr<ReplanningProblem> withTighterTolerances(const ReplanningProblem& p,
                                                                double factor = 1e-4) {
  auto q = std::make_shared<ReplanningProblem>(p);
  q->sim_options.rtol *= factor;
  q->sim_options.voltage_tolerance_v *= factor;
  q->sim_options.temperature_tolerance_k *= factor;
  return q;
}

inline Scenario uncertainPaper10(const UncertaintySettings& u = mildUncertainty(), double wind_mps = 3.0) {
  Scenario s = bundledScenario("paper-10wp");
  Environment env;
  env.wind = WindForecast{wind_mps, 250.0};
  s.environment = env;
  s.uncertainty = u;
  return s;
}

}  // namespace pdm::test
