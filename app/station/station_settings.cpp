// SPDX-License-Identifier: GPL-3.0-or-later
#include "station_settings.h"

#include <QSettings>
#include <algorithm>

namespace pdm::station {

StationSettings StationSettings::load(QSettings& s) {
  StationSettings out;
  out.default_planner = s.value("planning/defaultPlanner", out.default_planner).toString();
  out.curve_dt_s = std::clamp(s.value("planning/curveDt", out.curve_dt_s).toDouble(), 0.1, 60.0);
  out.units = gui::DisplayUnits::fromKey(s.value("display/units", out.units.key()).toString());
  out.autosave_interval_s =
      std::clamp(s.value("files/autosaveInterval", out.autosave_interval_s).toInt(), 0, 3600);
  out.tile_directory = s.value("map/tileDirectory", out.tile_directory).toString();
  out.export_land = s.value("export/land", out.export_land).toBool();
  // An unknown autopilot (a hand-edited file) falls back to the default rather than exporting garbage.
  const QString firmware = s.value("export/firmware", out.export_firmware).toString();
  if (firmware == QLatin1String("ardupilot") || firmware == QLatin1String("px4")) out.export_firmware = firmware;
  return out;
}

void StationSettings::save(QSettings& s) const {
  s.setValue("planning/defaultPlanner", default_planner);
  s.setValue("planning/curveDt", curve_dt_s);
  s.setValue("display/units", units.key());
  s.setValue("files/autosaveInterval", autosave_interval_s);
  s.setValue("map/tileDirectory", tile_directory);
  s.setValue("export/land", export_land);
  s.setValue("export/firmware", export_firmware);
}

}  // namespace pdm::station
