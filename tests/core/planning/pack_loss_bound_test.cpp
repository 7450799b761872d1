// SPDX-License-Identifier: GPL-3.0-or-later
// The pack-loss bound of the certificate (planning/pack_loss_bound.h) against the circuit itself: the
// battery model driven through seeded current profiles, its internal loss (bulk energy given less energy
// delivered) integrated, and the bound's sum over the profile's stretches less the start's allowance.
#include "planning/pack_loss_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "small_problems.h"

namespace pdm {
namespace {

struct Discharge {
  double loss_j = 0.0;  // int (V_b i_b - V i) dt
  BatteryState end;
};

// Classic RK4 at 0.05 s, far below the circuit's time constants (about 1 s and 13 s): the integration error
// is orders below the losses compared.
Discharge drive(const BatteryModel& battery, BatteryState s,
                const std::vector<std::pair<double, double>>& profile) {
  const BatteryParams& p = battery.params();
  const double dt = 0.05;
  Discharge out;
  auto rate = [&](const BatteryState& x, double i) {  // d/dt of the state and of the loss
    BatteryState d;
    battery.derivatives(x, i, d);
    const double v = battery.terminalVoltage(x);
    const double v_b = x.q_b / battery.bulkCapacitance(battery.soc(x.q_b));
    return std::pair{d, v_b * (i + v / p.Rp) - v * i};
  };
  auto add = [](const BatteryState& x, const BatteryState& d, double h) {
    BatteryState y = x;
    y.q_b += h * d.q_b;
    y.q_cp += h * d.q_cp;
    y.q_cs += h * d.q_cs;
    y.temp_k += h * d.temp_k;
    return y;
  };
  for (const auto& [duration, current] : profile) {
    for (double t = 0.0; t < duration - 1e-9; t += dt) {
      const auto [k1, l1] = rate(s, current);
      const auto [k2, l2] = rate(add(s, k1, dt / 2), current);
      const auto [k3, l3] = rate(add(s, k2, dt / 2), current);
      const auto [k4, l4] = rate(add(s, k3, dt), current);
      BatteryState d;
      d.q_b = (k1.q_b + 2 * k2.q_b + 2 * k3.q_b + k4.q_b) / 6;
      d.q_cp = (k1.q_cp + 2 * k2.q_cp + 2 * k3.q_cp + k4.q_cp) / 6;
      d.q_cs = (k1.q_cs + 2 * k2.q_cs + 2 * k3.q_cs + k4.q_cs) / 6;
      d.temp_k = (k1.temp_k + 2 * k2.temp_k + 2 * k3.temp_k + k4.temp_k) / 6;
      s = add(s, d, dt);
      out.loss_j += dt * (l1 + 2 * l2 + 2 * l3 + l4) / 6;
    }
  }
  out.end = s;
  return out;
}

// The bound's sum over the profile: each stretch a known duration at power V i (so i = p / V exactly).
double boundOf(const PackLossBound& bound, double voltage,
               const std::vector<std::pair<double, double>>& profile, const VehicleState& start) {
  double sum = 0.0;
  for (const auto& [duration, current] : profile) sum += bound.power(duration, voltage * current);
  return sum - bound.allowance(start);
}

}  // namespace

TEST(PackLossBound, BelowWhatTheCircuitLosesAndCloseToItAtASteadyCurrent) {
  const auto problem = buildReplanningProblem(test::randomScenario(5, 1));
  const BatteryModel& battery = problem->model->battery();
  const double voltage = 50.0;  // any value: the stretches' powers are built from it
  const double home_z = problem->waypoint(problem->home_id).z_m;
  // No climbs here: k_max 0 and z_ref at home leave the branches' allowance alone.
  auto boundWith = [&](double a) { return PackLossBound(*problem, a, voltage, 0.0, home_z, 0.0); };

  // At a steady current the tangent is exact: the bound misses only the branches' first seconds.
  VehicleState start = problem->start;
  start.battery = battery.initialState(1.0);
  const std::vector<std::pair<double, double>> steady{{1200.0, 20.0}};
  const Discharge d = drive(battery, start.battery, steady);
  const double b = boundOf(boundWith(20.0), voltage, steady, start);
  EXPECT_LE(b, d.loss_j);
  EXPECT_GE(b, 0.9 * d.loss_j) << "bound " << b << " J, lost " << d.loss_j << " J";

  // Seeded profiles of 12 stretches, 1 to 300 s at 0 to 60 A (zero-current glides included), each from a
  // state whose branches are charged by 2 minutes at 30 A, for a below, at and above the mean current.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> seconds(1.0, 300.0), amps(0.0, 60.0);
  int checked = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<std::pair<double, double>> profile;
    double charge = 0.0, time = 0.0;
    for (int k = 0; k < 12; ++k) {
      profile.emplace_back(seconds(rng), k % 5 == 4 ? 0.0 : amps(rng));
      charge += profile.back().first * profile.back().second;
      time += profile.back().first;
    }
    VehicleState warm = problem->start;
    warm.battery = drive(battery, battery.initialState(1.0), {{120.0, 30.0}}).end;
    const Discharge lost = drive(battery, warm.battery, profile);
    for (double share : {0.5, 1.0, 2.0}) {
      const double a = share * charge / time;
      EXPECT_LE(boundOf(boundWith(a), voltage, profile, warm), lost.loss_j)
          << "trial " << trial << ", a " << a;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 18);
}

}  // namespace pdm
