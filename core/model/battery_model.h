// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Daigle et al. equivalent-circuit battery (docs/simulator.md#battery-and-temperatures): bulk capacitor,
// ohmic and concentration-polarisation RC pairs, parasitic resistance, lumped temperature. Stateless apart
// from its parameters: the state lives in the caller's vector, so one model serves many threads.

#include "model/battery_params.h"

namespace pdm {

struct BatteryState {
  double q_b = 0.0;     // C, bulk charge
  double q_cp = 0.0;    // C, concentration polarisation charge
  double q_cs = 0.0;    // C, ohmic (surface) charge
  double temp_k = 0.0;  // K
};

class BatteryModel {
 public:
  explicit BatteryModel(const BatteryParams& params) : p_(params) {}

  [[nodiscard]] const BatteryParams& params() const { return p_; }
  [[nodiscard]] BatteryState initialState(double soc = 1.0) const;

  [[nodiscard]] double soc(double q_b) const { return 1.0 - (p_.qMax - q_b) / p_.CMax; }  // eq 19
  [[nodiscard]] double bulkCapacitance(double soc) const;
  [[nodiscard]] double polarisationResistance(double soc) const;  // eq 20
  // Terminal voltage V = V_b - V_cp - V_cs; depends on the state only, not on the present current.
  [[nodiscard]] double terminalVoltage(const BatteryState& s) const;
  // h_e = min(SoC, (V - VEOD) / VDropoff), clamped to [0, 1].
  [[nodiscard]] double energyIndex(const BatteryState& s) const;
  [[nodiscard]] bool endOfDischarge(const BatteryState& s) const { return terminalVoltage(s) < p_.VEOD; }

  // d/dt of (q_b, q_cp, q_cs, temp_k) at discharge current `current_a` (> 0 discharging).
  void derivatives(const BatteryState& s, double current_a, BatteryState& ds) const;

 private:
  // The terminal voltage with the state's SoC already known.
  [[nodiscard]] double terminalVoltageAt(const BatteryState& s, double soc) const;

  BatteryParams p_;
};

}  // namespace pdm
