// SPDX-License-Identifier: GPL-3.0-or-later
#include "curve_quantities.h"

#include <QCoreApplication>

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
  static const std::vector<std::vector<CurveQuantity>> table = {
      {{tr("SoC"), [](const TrajectorySample& s) { return s.soc; }, kBlue},
       {tr("voltage"), [](const TrajectorySample& s) { return s.voltage_v; }, kOrange, true, false, true}},
      {{tr("motor 1"), [](const TrajectorySample& s) { return s.motor1_temp_c; }, kBlue},
       {tr("motor 2"), [](const TrajectorySample& s) { return s.motor2_temp_c; }, kVermillion, true},
       {tr("battery"), [](const TrajectorySample& s) { return s.battery_temp_c; }, kGreen, false, true}},
      {{tr("energy index"), [](const TrajectorySample& s) { return s.energy_index; }, kGreen},
       {tr("health index"), [](const TrajectorySample& s) { return s.health_index; }, kPurple, true}},
  };
  return table;
}

}  // namespace pdm::gui
