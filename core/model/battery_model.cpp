// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/battery_model.h"

#include <algorithm>
#include <cmath>

namespace pdm {

BatteryState BatteryModel::initialState(double soc) const {
  BatteryState s;
  s.q_b = p_.qMax - (1.0 - soc) * p_.CMax;
  s.temp_k = p_.Ta;
  return s;
}

double BatteryModel::bulkCapacitance(double soc) const {
  return ((p_.Cbp0 * soc + p_.Cbp1) * soc + p_.Cbp2) * soc + p_.Cbp3;
}

double BatteryModel::polarisationResistance(double soc) const {
  return p_.Rcp0 + p_.Rcp1 * std::exp(p_.Rcp2 * (1.0 - soc));
}

double BatteryModel::terminalVoltage(const BatteryState& s) const {
  return terminalVoltageAt(s, soc(s.q_b));
}

double BatteryModel::terminalVoltageAt(const BatteryState& s, double soc) const {
  const double v_b = s.q_b / bulkCapacitance(soc);
  return v_b - s.q_cp / p_.Ccp - s.q_cs / p_.Cs;
}

double BatteryModel::energyIndex(const BatteryState& s) const {
  const double x = soc(s.q_b);  // once: the voltage needs it too
  const double by_voltage = (terminalVoltageAt(s, x) - p_.VEOD) / p_.VDropoff;
  return std::clamp(std::min(x, by_voltage), 0.0, 1.0);
}

void BatteryModel::derivatives(const BatteryState& s, double current_a, BatteryState& ds) const {
  const double x = soc(s.q_b);
  const double r_cp = polarisationResistance(x);
  const double v_cp = s.q_cp / p_.Ccp;
  const double v_cs = s.q_cs / p_.Cs;
  const double v = s.q_b / bulkCapacitance(x) - v_cp - v_cs;
  const double i_b = current_a + v / p_.Rp;
  ds.q_b = -i_b;
  ds.q_cp = i_b - v_cp / r_cp;
  ds.q_cs = i_b - v_cs / p_.Rs;
  ds.temp_k =
      (p_.ha * (p_.Ta - s.temp_k) + p_.hcs * v_cs * v_cs / p_.Rs + p_.hcp * v_cp * v_cp / r_cp) / p_.Jt;
}

}  // namespace pdm
