// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Edits StationSettings: default planner (from the registry's names), curve output interval, display
// units, autosave interval, offline map tile folder. Works on a copy; settings() returns the edited values after accept().
// GUI thread only.
#include <QDialog>
#include <QStringList>

#include "station_settings.h"

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace pdm::station {

class SettingsDialog : public QDialog {
  Q_OBJECT

 public:
  SettingsDialog(const StationSettings& settings, const QStringList& planners, QWidget* parent = nullptr);
  [[nodiscard]] StationSettings settings() const;

 private:
  StationSettings initial_;
  QComboBox* planner_;
  QDoubleSpinBox* dt_;
  QComboBox* units_;
  QSpinBox* autosave_;
  QLineEdit* tiles_;
  QComboBox* mission_end_;
  QComboBox* firmware_;
};

}  // namespace pdm::station
