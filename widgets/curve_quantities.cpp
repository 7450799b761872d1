// SPDX-License-Identifier: GPL-3.0-or-later
#include "curve_quantities.h"

#include <QCoreApplication>

#include "uncertainty/banded_curves.h"

namespace pdm::gui {
namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("CurvePanel", text);
}

const QColor kBlue(0, 114, 178), kOrange(230, 159, 0), kGreen(0, 158, 115), kVermillion(213, 94, 0),
    kPurple(204, 121, 167);

}  // namespace

const std::vector<std::vector<CurveQuantity>>& curveQuantities() {
  // Built on first use: the translations need the application.
  auto band = [](BandQuantity q) { return static_cast<int>(q); };
  static const std::vector<std::vector<CurveQuantity>> table = {
      {{tr("SoC"), [](const TrajectorySample& s) { return s.soc; }, kBlue, false, false, false,
        band(BandQuantity::Soc)},
       {tr("voltage"), [](const TrajectorySample& s) { return s.voltage_v; }, kOrange, true, false, true,
        band(BandQuantity::Voltage)}},
      {{tr("motor 1"), [](const TrajectorySample& s) { return s.motor1_temp_c; }, kBlue, false, false, false,
        band(BandQuantity::Motor1Temp)},
       {tr("motor 2"), [](const TrajectorySample& s) { return s.motor2_temp_c; }, kVermillion, true, false, false,
        band(BandQuantity::Motor2Temp)},
       {tr("battery"), [](const TrajectorySample& s) { return s.battery_temp_c; }, kGreen, false, true, false,
        band(BandQuantity::BatteryTemp)}},
      {{tr("energy index"), [](const TrajectorySample& s) { return s.energy_index; }, kGreen, false, false, false,
        band(BandQuantity::EnergyIndex)},
       {tr("health index"), [](const TrajectorySample& s) { return s.health_index; }, kPurple, true, false, false,
        band(BandQuantity::HealthIndex)}},
  };
  return table;
}

}  // namespace pdm::gui
