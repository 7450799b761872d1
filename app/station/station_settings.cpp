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
  out.show_tracks = s.value("map/showTracks", out.show_tracks).toBool();
  out.export_land = s.value("export/land", out.export_land).toBool();
  // An unknown autopilot (a hand-edited file) falls back to the default rather than exporting garbage.
  const std::string firmware = s.value("export/firmware").toString().toStdString();
  out.export_firmware = firmwareFromName(firmware).value_or(out.export_firmware);
  return out;
}

void StationSettings::save(QSettings& s) const {
  s.setValue("planning/defaultPlanner", default_planner);
  s.setValue("planning/curveDt", curve_dt_s);
  s.setValue("display/units", units.key());
  s.setValue("files/autosaveInterval", autosave_interval_s);
  s.setValue("map/tileDirectory", tile_directory);
  s.setValue("map/showTracks", show_tracks);
  s.setValue("export/land", export_land);
  const std::string_view firmware = firmwareName(export_firmware);
  s.setValue("export/firmware", QString::fromUtf8(firmware.data(), static_cast<qsizetype>(firmware.size())));
}

}  // namespace pdm::station
