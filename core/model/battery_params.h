// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Parameters of the Daigle et al. equivalent-circuit battery (NASA ProgPy BatteryCircuit), SI units.
// A plain value type; `defaultCell()` is the published single cell, `pack()` scales it to Ns cells in series
// with a parallel (capacity) factor k so that the pack voltage is Ns x the cell's at k x the cell's current.

namespace pdm {

struct BatteryParams {
  double qMax = 7856.3254;     // C, maximum bulk charge
  double CMax = 7777.0;        // C, maximum capacity (eq 19)
  double VEOD = 3.0;           // V, end-of-discharge voltage
  double VDropoff = 0.1;       // V, voltage span over which the energy index falls to 0 above VEOD
  double Rp = 1e4;             // ohm, parasitic (self-discharge) resistance
  double Cbp0 = -230.0;        // F, bulk capacitance C_b = Cbp0 SoC^3 + Cbp1 SoC^2 + Cbp2 SoC + Cbp3
  double Cbp1 = 1.2;           // F
  double Cbp2 = 2079.9;        // F
  double Cbp3 = 27.055726;     // F
  double Rs = 0.0538926;       // ohm, ohmic (I-R) drop resistance, in parallel with Cs
  double Cs = 234.387;         // F
  double Rcp0 = 0.0697776;     // ohm, concentration polarisation R_cp = Rcp0 + Rcp1 exp(Rcp2 (1 - SoC)) (eq 20)
  double Rcp1 = 1.50528e-17;   // ohm
  double Rcp2 = 37.223;        // -
  double Ccp = 14.8223;        // F
  double Ta = 292.1;           // K, ambient temperature of the battery thermal model
  double Jt = 800.0;           // J/K, thermal inertia
  double ha = 0.5;             // W/K, heat transfer to ambient
  double hcp = 19.0;           // -, heating weight of the polarisation branch
  double hcs = 1.0;            // -, heating weight of the ohmic branch

  static BatteryParams defaultCell() { return {}; }

  // Pack of `cells_series` cells in series and `parallel_factor` in parallel (docs/simulator.md#battery-and-temperatures).
  [[nodiscard]] BatteryParams pack(int cells_series, double parallel_factor) const {
    BatteryParams p = *this;
    const double ns = cells_series;
    const double k = parallel_factor;
    p.qMax *= k;
    p.CMax *= k;
    p.Cbp0 *= k / ns;
    p.Cbp1 *= k / ns;
    p.Cbp2 *= k / ns;
    p.Cbp3 *= k / ns;
    p.Cs *= k / ns;
    p.Ccp *= k / ns;
    p.Rs *= ns / k;
    p.Rcp0 *= ns / k;
    p.Rcp1 *= ns / k;
    p.Rp *= ns / k;
    p.VEOD *= ns;
    p.VDropoff *= ns;
    p.Jt *= ns * k;
    p.ha *= ns * k;
    return p;
  }

  // The same cell (or pack) aged: qMax, CMax and Cbp0..Cbp3 x capacity_fraction (the voltage curve over a
  // charge that much smaller), Rs, Rcp0 and Rcp1 x resistance_factor (docs/battery.md). 1, 1: unchanged.
  [[nodiscard]] BatteryParams withHealth(double capacity_fraction, double resistance_factor) const {
    BatteryParams p = *this;
    if (capacity_fraction != 1.0) {
      const double f = capacity_fraction;
      p.qMax *= f;
      p.CMax *= f;
      p.Cbp0 *= f;
      p.Cbp1 *= f;
      p.Cbp2 *= f;
      p.Cbp3 *= f;
    }
    if (resistance_factor != 1.0) {
      p.Rs *= resistance_factor;
      p.Rcp0 *= resistance_factor;
      p.Rcp1 *= resistance_factor;
    }
    return p;
  }

  bool operator==(const BatteryParams&) const = default;
};

}  // namespace pdm
