// SPDX-License-Identifier: GPL-3.0-or-later
// The stored energy of the battery circuit: the Edge 540's full pack holds what 43200 C at its voltages
// hold, the quadrature agrees with a much finer one, and the RC pairs add their capacitor energy.
#include "model/battery_energy.h"

#include <gtest/gtest.h>

#include "model/vehicle_model.h"
#include "support/test_scenarios.h"

namespace pdm {
namespace {

VehicleModel edge540Model() {
  const Scenario sc = test::bundledScenario("paper-10wp");
  return VehicleModel(sc.vehicle, sc.home.alt_amsl_m);
}

TEST(BatteryEnergy, AFullEdge540PackHoldsItsChargeTimesItsVoltages) {
  const VehicleModel model = edge540Model();
  const BatteryModel& b = model.battery();
  const BatteryState full = b.initialState(1.0);
  const double wh = storedEnergyJ(b, full) / kJoulesPerWattHour;
  // 43200 C between the bulk voltages at empty and at full (docs/simulator.md#battery-and-temperatures: ten cells in series).
  const BatteryState empty{b.params().qMax - b.params().CMax, 0.0, 0.0, full.temp_k};
  const double v_full = b.terminalVoltage(full), v_empty = b.terminalVoltage(empty);
  EXPECT_GT(wh, b.params().CMax * v_empty / kJoulesPerWattHour);
  EXPECT_LT(wh, b.params().CMax * v_full / kJoulesPerWattHour);
  EXPECT_NEAR(storedEnergyJ(b, empty), 0.0, 1e-9) << "counted from SoC 0";
}

TEST(BatteryEnergy, AgreesWithAFineTrapezoid) {
  const VehicleModel model = edge540Model();
  const BatteryModel& b = model.battery();
  const BatteryState s = b.initialState(0.6);
  const double q0 = b.params().qMax - b.params().CMax;
  const int n = 200000;
  const double h = (s.q_b - q0) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double q = q0 + i * h;
    sum += (i == 0 || i == n ? 0.5 : 1.0) * q / b.bulkCapacitance(b.soc(q));
  }
  const double fine =
      sum * h + 0.5 * s.q_cp * s.q_cp / b.params().Ccp + 0.5 * s.q_cs * s.q_cs / b.params().Cs;
  EXPECT_NEAR(storedEnergyJ(b, s), fine, 1e-9 * fine);
}

TEST(BatteryEnergy, TheRcPairsAddTheirCapacitorEnergy) {
  const VehicleModel model = edge540Model();
  const BatteryModel& b = model.battery();
  BatteryState s = b.initialState(0.8);
  const double bulk = storedEnergyJ(b, s);
  s.q_cp = 3.0;
  s.q_cs = -2.0;
  EXPECT_NEAR(storedEnergyJ(b, s) - bulk, 4.5 / b.params().Ccp + 2.0 / b.params().Cs, 1e-9 * bulk);
  BatteryState less = b.initialState(0.7);
  EXPECT_LT(storedEnergyJ(b, less), bulk);
}

}  // namespace
}  // namespace pdm
