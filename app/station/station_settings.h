// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The user's preferences, persisted with QSettings: default planner, output interval of the predicted
// curves, display units, autosave interval, the offline map's tile folder, how exported missions end. A plain
// value with load/save; GUI thread.
#include <QString>

#include "display_units.h"
#include "io/route_export.h"

class QSettings;

namespace pdm::station {

struct StationSettings {
  // The heuristic: it reached the proven optimum on every benchmark scenario and, on the hardest 25-waypoint
  // ones, in less time than the exact search (docs/benchmarks.md); empty: the registry's default.
  QString default_planner = QStringLiteral("beam");
  double curve_dt_s = 5.0;  // output interval of the predicted curves (the planner uses the scenario's)
  gui::DisplayUnits units;
  int autosave_interval_s = 60;  // 0: no autosave
  QString tile_directory;        // slippy tiles {z}/{x}/{y}.png under the map; empty: the metric grid only
  // Exported .plan / .waypoints missions: land at home instead of return-to-launch, for this autopilot, as
  // `pdm export --land --firmware` does (stored by its name).
  bool export_land = false;
  Firmware export_firmware = Firmware::ArduPilot;

  static StationSettings load(QSettings& settings);
  void save(QSettings& settings) const;
  bool operator==(const StationSettings&) const = default;
};

}  // namespace pdm::station
