// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/battery_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/battery_param_names.h"
#include "sim/battery_discharge.h"

namespace pdm {
namespace {

const BatteryParams kCell = BatteryParams::defaultCell();

TEST(BatteryModel, InitialStateIsFullAndAtAmbient) {
  const BatteryModel model(kCell);
  const BatteryState s = model.initialState();
  EXPECT_DOUBLE_EQ(s.q_b, 7856.3254);
  EXPECT_EQ(s.q_cp, 0.0);
  EXPECT_EQ(s.q_cs, 0.0);
  EXPECT_DOUBLE_EQ(s.temp_k, 292.1);
  // V = qMax / (Cbp0 + Cbp1 + Cbp2 + Cbp3) with both RC pairs empty.
  EXPECT_NEAR(model.terminalVoltage(s), 4.183, 1e-6);
  EXPECT_NEAR(model.initialState(0.5).q_b, 7856.3254 - 0.5 * 7777.0, 1e-9);
}

TEST(BatteryModel, SocFollowsEq19) {
  const BatteryModel model(kCell);
  EXPECT_DOUBLE_EQ(model.soc(kCell.qMax), 1.0);
  EXPECT_NEAR(model.soc(kCell.qMax - kCell.CMax), 0.0, 1e-12);
  EXPECT_NEAR(model.soc(kCell.qMax - 0.25 * kCell.CMax), 0.75, 1e-12);
  // qMax > CMax: the bulk capacitor still holds charge at SoC 0.
  EXPECT_NEAR(model.soc(kCell.qMax - kCell.CMax - 77.77), -0.01, 1e-12);
  EXPECT_NEAR(model.soc(model.initialState(0.3).q_b), 0.3, 1e-12);
}

TEST(BatteryModel, PolarisationResistanceFollowsEq20) {
  const BatteryModel model(kCell);
  // Hand values of Rcp0 + Rcp1 exp(Rcp2 (1 - SoC)).
  EXPECT_NEAR(model.polarisationResistance(1.0), 0.0697776, 1e-12);
  EXPECT_NEAR(model.polarisationResistance(0.5), 0.0697776018218, 1e-12);
  EXPECT_NEAR(model.polarisationResistance(0.0), 0.290253331, 1e-8);
}

TEST(BatteryModel, EnergyIndexIsMinimumOfSocAndVoltageMarginClamped) {
  const BatteryModel model(kCell);
  BatteryState s = model.initialState();
  EXPECT_DOUBLE_EQ(model.energyIndex(s), 1.0);  // SoC 1, voltage margin 11.8

  // The voltage margin rules: an ohmic drop leaving V = VEOD + VDropoff / 2 at full charge.
  s.q_cs = (model.terminalVoltage(s) - kCell.VEOD - 0.05) * kCell.Cs;
  EXPECT_NEAR(model.energyIndex(s), 0.5, 1e-9);

  // Below VEOD the margin is negative: clamped to 0, and the model reports end of discharge.
  s.q_cs = (model.terminalVoltage(model.initialState()) - kCell.VEOD + 0.01) * kCell.Cs;
  EXPECT_TRUE(model.endOfDischarge(s));
  EXPECT_EQ(model.energyIndex(s), 0.0);

  // The SoC rules when the voltage margin is wide: SoC 0.3 at rest has V_b ~ 3.74 V.
  BatteryState low = model.initialState(0.3);
  EXPECT_FALSE(model.endOfDischarge(low));
  EXPECT_NEAR(model.energyIndex(low), 0.3, 1e-12);

  // A negative SoC is clamped to 0 as well.
  EXPECT_EQ(model.energyIndex(model.initialState(-0.05)), 0.0);
}

TEST(BatteryModel, DerivativesAtRestMatchTheCircuit) {
  const BatteryModel model(kCell);
  const BatteryState s = model.initialState();
  BatteryState ds;
  model.derivatives(s, 4.0, ds);
  const double i_b = 4.0 + 4.183 / 1e4;  // load plus parasitic current
  EXPECT_NEAR(ds.q_b, -i_b, 1e-9);
  EXPECT_NEAR(ds.q_cp, i_b, 1e-9);  // both RC pairs empty: all of i_b charges them
  EXPECT_NEAR(ds.q_cs, i_b, 1e-9);
  EXPECT_EQ(ds.temp_k, 0.0);  // at ambient and no branch voltage: no heat flow
}

DischargeResult dischargeAt(const BatteryParams& p, double current_a) {
  DischargeOptions o;
  o.current_a = current_a;
  o.dt_s = 5.0;
  return simulateConstantCurrentDischarge(p, o);
}

// Compares the pack's discharge at k I with Ns x the cell's at I, sample by sample.
void expectPackMatchesCell(int ns, double k, double eod_tolerance_s) {
  const DischargeResult cell = dischargeAt(kCell, 4.0);
  const DischargeResult packed = dischargeAt(kCell.pack(ns, k), k * 4.0);
  ASSERT_TRUE(cell.reached_eod);
  ASSERT_TRUE(packed.reached_eod);
  EXPECT_NEAR(packed.eod_time_s, cell.eod_time_s, eod_tolerance_s);
  ASSERT_EQ(packed.samples.size(), cell.samples.size());
  for (std::size_t i = 0; i < cell.samples.size(); i += 30) {
    SCOPED_TRACE(cell.samples[i].t_s);
    EXPECT_EQ(packed.samples[i].t_s, cell.samples[i].t_s);
    EXPECT_NEAR(packed.samples[i].voltage_v, ns * cell.samples[i].voltage_v, 1e-7 * ns);
    EXPECT_NEAR(packed.samples[i].soc, cell.samples[i].soc, 1e-9);
  }
  EXPECT_NEAR(packed.samples.back().voltage_v, ns * kCell.VEOD, 1e-6 * ns);
}

TEST(BatteryModel, PackOfNsCellsAtKTimesCurrentGivesNsTimesCellVoltage) {
  // Power-of-two factors scale every floating-point operation exactly: the same discharge to the last bit.
  expectPackMatchesCell(4, 2.0, 0.0);
  // The Edge 540 pack (docs/simulator.md#battery-and-temperatures): equal up to rounding, far inside the integrator's
  // tolerance (rtol 1e-8 of 1830 s is 2e-5 s).
  expectPackMatchesCell(10, 43200.0 / 7856.3254, 1e-5);
  EXPECT_TRUE(checkBatteryParams(kCell.pack(10, 43200.0 / 7856.3254)).empty());
}

TEST(BatteryModel, PackScalesTheInitialState) {
  const BatteryParams pack = kCell.pack(4, 2.0);
  const BatteryModel cell_model(kCell);
  const BatteryModel pack_model(pack);
  EXPECT_DOUBLE_EQ(pack_model.initialState().q_b, 2.0 * cell_model.initialState().q_b);
  EXPECT_NEAR(pack_model.terminalVoltage(pack_model.initialState()), 4.0 * 4.183, 1e-5);
  EXPECT_DOUBLE_EQ(pack_model.polarisationResistance(0.2), 2.0 * cell_model.polarisationResistance(0.2));
}

}  // namespace
}  // namespace pdm
