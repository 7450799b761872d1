// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The user's preferences, persisted with QSettings: default planner, output interval of the predicted
// curves, display units, autosave interval, the offline map's tile folder, whether the map shows predicted
// tracks, how exported missions end. A plain value with load/save; GUI thread.
#include <QString>

#include "display_units.h"
#include "io/route_export.h"

class QSettings;

namespace pdm::station {

struct StationSettings {
  // The heuristic: it reached the proven optimum on every benchmark scenario and, on the hardest 25-waypoint
  // ones, in less time than the exact search (docs/benchmarks.md); empty: the registry's default.
  QString default_planner = QStringLiteral("beam");
  // Output interval of the predicted curves and map tracks (the planner uses the scenario's): 1 s draws a
  // turn of 280 m radius flown at 31.7 m/s as chords of 32 m, within 0.5 m of the arc, where 5 s is 10 m off.
  double curve_dt_s = 1.0;
  gui::DisplayUnits units;
  int autosave_interval_s = 60;  // 0: no autosave
  QString tile_directory;        // slippy tiles {z}/{x}/{y}.png under the map; empty: the metric grid only
  bool show_tracks = true;  // View > Predicted Tracks: the simulated ground tracks over the straight legs
  // Exported .plan / .waypoints missions: land at home instead of return-to-launch, for this autopilot, as
  // `pdm export --land --firmware` does (stored by its name).
  bool export_land = false;
  Firmware export_firmware = Firmware::ArduPilot;

  static StationSettings load(QSettings& settings);
  void save(QSettings& settings) const;
  bool operator==(const StationSettings&) const = default;
};

}  // namespace pdm::station
