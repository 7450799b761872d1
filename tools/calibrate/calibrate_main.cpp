// SPDX-License-Identifier: GPL-3.0-or-later
// pdm-calibrate: searches the plausible box of the vehicle and fault parameters that the paper leaves open
// for values that bring the optimal rewards of paper-07 .. paper-10 to Table 2 (236, 298, 383, 413) while
// keeping the calibration targets of docs/calibration.md (healthy paper-10 initial route lands with SoC
// in [0.1, 0.3]; straight cruise at v_c lasts >= 25 min). Random sampling, then a local search around the
// best point. Deterministic for a seed. Prints every improvement and the best parameter set as JSON.
//
//   pdm-calibrate [--samples N] [--refine N] [--seed S] [--planner bt-safe] [--calls-weight W] [--scenarios DIR]
//                 [--pf-weight W] [--pf-runs N] [--pf-margin F]
// --calls-weight W adds W |log(calls / paper calls)| per scenario, to prefer the paper's looseness (use
// with --planner bt, whose calls are the paper's n). --pf-weight W runs PF with K = 10 (N seeds, default 30)
// on each scenario and adds W times its shortfall against Table 3's fraction of the optimum (97.5, 95.8,
// 96.2, 92.7 %; plus F with --pf-margin) plus W times its calls beyond Table 3's (as a fraction of them).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "io/scenario_io.h"
#include "mission/mission_flight.h"
#include "planning/planner_registry.h"

namespace {

struct Knob {
  const char* name;
  double lo, hi;
  double value;
};

// The parameters with their plausible ranges (reasons in docs/calibration.md).
std::vector<Knob> knobs(const pdm::Scenario& s) {
  const pdm::VehicleParams& v = s.vehicle;
  return {
      {"fault_fraction", 0.05, 0.95, s.faults.front().onset.fraction},
      {"motor_thermal_inertia_j_per_k", 800, 8000, v.motor_thermal_inertia_j_per_k},
      {"motor_nominal_temp_c", 35, 55, v.motor_nominal_temp_c},
      {"mass_kg", 10, 16, v.mass_kg},
      {"airframe_cd0", 0.008, 0.03, v.airframe_cd0},
      {"motor_max_power_w", 3000, 9000, v.motor_max_power_w},
      {"motor_resistance_ohm", 0.01, 0.06, v.motor_resistance_ohm},
      {"cruise_speed_mps", 28, 40, v.cruise_speed_mps},
      {"gamma_max_deg", 8, 20, v.gamma_max_deg},
      {"accel_mps2", 0.3, 1.5, v.accel_mps2},
      {"motor_cooling_speed_exponent", 0.0, 1.0, v.motor_cooling_speed_exponent},
  };
}

void apply(const std::vector<Knob>& k, pdm::Scenario& s) {
  pdm::VehicleParams& v = s.vehicle;
  s.faults.front().onset.fraction = k[0].value;
  v.motor_thermal_inertia_j_per_k = k[1].value;
  v.motor_nominal_temp_c = k[2].value;
  v.mass_kg = k[3].value;
  v.airframe_cd0 = k[4].value;
  v.motor_max_power_w = k[5].value;
  v.motor_resistance_ohm = k[6].value;
  v.cruise_speed_mps = k[7].value;
  v.gamma_max_deg = k[8].value;
  v.accel_mps2 = k[9].value;
  v.motor_cooling_speed_exponent = k[10].value;
  v.initial_motor_temp_c = v.motor_nominal_temp_c;
}

struct Rng {
  unsigned long long s;
  double uniform() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

constexpr double kPaperReward[4] = {236, 298, 383, 413};
constexpr double kPaperCalls[4] = {57, 241, 1598, 10117};
double g_calls_weight = 0.0;   // weight of |log(calls / paper calls)| in the error (0: rewards only)
constexpr double kPaperPfFraction[4] = {0.975, 0.958, 0.962, 0.927};  // Table 3 over Table 2
constexpr double kPaperPfCalls[4] = {145.6, 199.2, 292.0, 331.2};
double g_pf_weight = 0.0;      // weight of PF K=10's shortfall (0: PF not run)
double g_pf_margin = 0.0;      // asked above Table 3's fractions, so that other seeds meet them too
int g_pf_runs = 30;

struct Score {
  double error = 1e9;            // sum of relative reward errors (plus penalties)
  double rewards[4] = {0, 0, 0, 0};
  long calls[4] = {0, 0, 0, 0};
  double pf_fraction[4] = {0, 0, 0, 0};  // PF K=10's mean reward over the optimum
  double pf_calls[4] = {0, 0, 0, 0};
  std::vector<int> routes[4];
  double soc_landing = 0.0;
  double cruise_min = 0.0;
  int scenarios_run = 0;
};

Score evaluate(const std::vector<pdm::Scenario>& base, const std::vector<Knob>& k, const std::string& planner,
               const pdm::PlannerRegistry& registry) {
  Score sc;
  sc.error = 0.0;
  // Calibration target (1): the healthy vehicle completes paper-10's initial route with margin.
  pdm::Scenario healthy = base[3];
  apply(k, healthy);
  healthy.faults.clear();
  for (auto& w : healthy.waypoints)
    if (w.airspeed_mps >= 2 * healthy.vehicle.cruise_speed_mps) return sc;
  auto model = std::make_shared<const pdm::VehicleModel>(healthy.vehicle, healthy.home.alt_amsl_m);
  pdm::Simulator sim(model, pdm::simulatorOptions(healthy));
  const auto flight = pdm::flyInitialRoute(sim, healthy, false);
  sc.soc_landing = flight.outcome.ok() ? model->battery().soc(flight.outcome.end.battery.q_b) : 0.0;
  if (!flight.outcome.ok()) sc.error += 5.0;
  if (sc.soc_landing < 0.1) sc.error += 5.0 * (0.1 - sc.soc_landing);
  if (sc.soc_landing > 0.3) sc.error += 5.0 * (sc.soc_landing - 0.3);
  // Straight cruise at v_c from a full pack.
  pdm::Scenario cruise = healthy;
  cruise.waypoints.resize(2);
  cruise.waypoints[1].x_m = 500000;
  cruise.waypoints[1].y_m = 0;
  cruise.waypoints[1].z_m = 0;
  cruise.waypoints[1].airspeed_mps = cruise.vehicle.cruise_speed_mps;
  pdm::Simulator csim(model, pdm::simulatorOptions(cruise));
  const auto leg = csim.flyLeg(csim.missionStart(cruise.waypoints[0], cruise.waypoints[1]), cruise.waypoints[1]);
  sc.cruise_min = leg.failure_time_s / 60.0;
  if (sc.cruise_min < 25) sc.error += 0.2 * (25 - sc.cruise_min);
  if (sc.cruise_min > 35) sc.error += 0.2 * (sc.cruise_min - 35);  // docs/simulator.md: about 25-35 min
  // Target (2): the optima of the four paper scenarios; stop early once clearly off.
  for (int i = 0; i < 4; ++i) {
    pdm::Scenario s = base[i];
    apply(k, s);
    const auto problem = pdm::buildReplanningProblem(s);
    auto p = registry.create(planner, registry.paramsFor(planner));
    const pdm::PlanResult r = p->solve(problem, pdm::StopCondition::after(std::chrono::seconds(20)), nullptr);
    sc.rewards[i] = r.has_solution ? r.best_reward : 0.0;
    sc.calls[i] = r.counters.calls;
    sc.routes[i] = r.best_route;
    sc.scenarios_run = i + 1;
    sc.error += std::abs(sc.rewards[i] - kPaperReward[i]) / kPaperReward[i];
    // Issue 3 requires every optimum within 10 % of the paper's: beyond that a point is only a step.
    if (std::abs(sc.rewards[i] - kPaperReward[i]) > 0.10 * kPaperReward[i]) sc.error += 0.5;
    if (g_calls_weight > 0)
      sc.error += g_calls_weight * std::abs(std::log(std::max<double>(1.0, sc.calls[i]) / kPaperCalls[i]));
    if (g_pf_weight > 0 && sc.rewards[i] > 0) {
      double reward = 0, calls = 0;
      for (int seed = 1; seed <= g_pf_runs; ++seed) {
        pdm::PlannerParams params = registry.paramsFor("pf");
        params.set("particles", "10");
        params.set("seed", std::to_string(seed));
        auto pf = registry.create("pf", params);
        const pdm::PlanResult r = pf->solve(problem, pdm::StopCondition::after(std::chrono::seconds(20)), nullptr);
        reward += r.has_solution ? r.best_reward : 0.0;
        calls += static_cast<double>(r.counters.calls);
      }
      sc.pf_fraction[i] = reward / g_pf_runs / sc.rewards[i];
      sc.pf_calls[i] = calls / g_pf_runs;
      sc.error += g_pf_weight * (std::max(0.0, kPaperPfFraction[i] + g_pf_margin - sc.pf_fraction[i]) +
                                 std::max(0.0, sc.pf_calls[i] / kPaperPfCalls[i] - 1.0));
    }
    if (std::abs(sc.rewards[i] - kPaperReward[i]) > 0.15 * kPaperReward[i]) {
      sc.error += 1.0 * (3 - i);   // the scenarios not run count as badly off
      break;
    }
  }
  return sc;
}

void print(const std::vector<Knob>& k, const Score& s, const char* tag) {
  std::printf("%s error %.4f | rewards", tag, s.error);
  for (int i = 0; i < s.scenarios_run; ++i) std::printf(" %.0f", s.rewards[i]);
  if (g_pf_weight > 0) {
    std::printf(" | pf");
    for (int i = 0; i < s.scenarios_run; ++i) std::printf(" %.1f%%/%.0f", 100 * s.pf_fraction[i], s.pf_calls[i]);
  }
  std::printf(" | soc %.3f cruise %.1f min |", s.soc_landing, s.cruise_min);
  for (const Knob& x : k) std::printf(" %s=%.4g", x.name, x.value);
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int samples = 200, refine = 200;
  unsigned long long seed = 1;
  std::string planner = "bt-safe";
  std::string dir = PDM_SOURCE_DIR "/scenarios";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--samples")) samples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--refine")) refine = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed")) seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--planner")) planner = argv[i + 1];
    else if (!std::strcmp(argv[i], "--scenarios")) dir = argv[i + 1];
    else if (!std::strcmp(argv[i], "--calls-weight")) g_calls_weight = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--pf-weight")) g_pf_weight = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--pf-runs")) g_pf_runs = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--pf-margin")) g_pf_margin = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: pdm-calibrate [--samples N] [--refine N] [--seed S] [--planner NAME] [--calls-weight W] [--scenarios DIR] [--pf-weight W] [--pf-runs N] [--pf-margin F]\n");
      return 2;
    }
  }
  std::vector<pdm::Scenario> base;
  for (const char* n : {"paper-07wp", "paper-08wp", "paper-09wp", "paper-10wp"}) {
    auto r = pdm::loadScenarioFile(dir + "/" + n + ".json");
    if (!r.ok()) {
      std::fprintf(stderr, "pdm-calibrate: cannot load %s/%s.json\n", dir.c_str(), n);
      return 2;
    }
    base.push_back(*r.scenario);
  }
  const pdm::PlannerRegistry registry = pdm::makePlannerRegistry();
  if (!registry.find(planner)) {
    std::fprintf(stderr, "pdm-calibrate: unknown planner %s\n", planner.c_str());
    return 2;
  }
  Rng rng{seed * 2654435761ull + 1};
  std::vector<Knob> best = knobs(base[0]);
  Score best_score = evaluate(base, best, planner, registry);
  print(best, best_score, "start");
  for (int i = 0; i < samples; ++i) {
    std::vector<Knob> k = knobs(base[0]);
    for (Knob& x : k) x.value = x.lo + (x.hi - x.lo) * rng.uniform();
    const Score s = evaluate(base, k, planner, registry);
    if (s.error < best_score.error) {
      best = k;
      best_score = s;
      print(best, best_score, "sample");
    }
  }
  for (int i = 0; i < refine; ++i) {
    std::vector<Knob> k = best;
    const double scale = 0.1 * (1.0 - 0.8 * i / std::max(1, refine));
    for (Knob& x : k) {
      if (rng.uniform() < 0.4) {
        x.value += (x.hi - x.lo) * scale * (2.0 * rng.uniform() - 1.0);
        x.value = std::min(x.hi, std::max(x.lo, x.value));
      }
    }
    const Score s = evaluate(base, k, planner, registry);
    if (s.error < best_score.error) {
      best = k;
      best_score = s;
      print(best, best_score, "refine");
    }
  }
  print(best, best_score, "best");
  std::printf("{\n");
  for (std::size_t i = 0; i < best.size(); ++i)
    std::printf("  \"%s\": %.6g%s\n", best[i].name, best[i].value, i + 1 < best.size() ? "," : "");
  std::printf("}\n");
  for (int i = 0; i < best_score.scenarios_run; ++i) {
    std::printf("paper-%02dwp: reward %.0f (paper %.0f), calls %ld, route", 7 + i, best_score.rewards[i],
                kPaperReward[i], best_score.calls[i]);
    for (int id : best_score.routes[i]) std::printf(" %d", id);
    std::printf("\n");
  }
  return 0;
}
