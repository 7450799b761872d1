// SPDX-License-Identifier: GPL-3.0-or-later
#include "settings_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>

namespace pdm::station {

SettingsDialog::SettingsDialog(const StationSettings& settings, const QStringList& planners, QWidget* parent)
    : QDialog(parent), initial_(settings) {
  setWindowTitle(tr("Settings"));
  planner_ = new QComboBox(this);
  planner_->setObjectName("defaultPlanner");
  planner_->addItem(tr("Registry default"), QString());
  for (const QString& p : planners) planner_->addItem(p, p);
  planner_->setCurrentIndex(std::max(0, planner_->findData(settings.default_planner)));
  planner_->setToolTip(tr("The planner selected when the station starts"));

  dt_ = new QDoubleSpinBox(this);
  dt_->setObjectName("curveDt");
  dt_->setRange(0.1, 60.0);
  dt_->setDecimals(1);
  dt_->setSuffix(tr(" s"));
  dt_->setValue(settings.curve_dt_s);
  dt_->setToolTip(
      tr("Output interval of the predicted curves and map tracks; the planner itself and the "
         "point of no return use the scenario's dt"));

  units_ = new QComboBox(this);
  units_->setObjectName("displayUnits");
  units_->addItem(tr("Metric (m, m/s)"), "metric");
  units_->addItem(tr("Aviation (ft, kt)"), "aviation");
  units_->setCurrentIndex(settings.units.system == gui::UnitSystem::Aviation ? 1 : 0);
  units_->setToolTip(tr("Units of the map and the waypoint table; files always hold SI units"));

  autosave_ = new QSpinBox(this);
  autosave_->setObjectName("autosaveInterval");
  autosave_->setRange(0, 3600);
  autosave_->setSuffix(tr(" s"));
  autosave_->setSpecialValueText(tr("off"));
  autosave_->setValue(settings.autosave_interval_s);
  autosave_->setToolTip(tr("How often unsaved changes are written to the recovery file"));

  tiles_ = new QLineEdit(settings.tile_directory, this);
  tiles_->setObjectName("tileDirectory");
  tiles_->setPlaceholderText(tr("none: metric grid only"));
  tiles_->setClearButtonEnabled(true);
  tiles_->setToolTip(
      tr("Folder of offline map tiles in the OpenStreetMap layout {z}/{x}/{y}.png, drawn "
         "under the map around the mission's home"));
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Offline map tiles"), tiles_->text());
    if (!dir.isEmpty()) tiles_->setText(dir);
  });
  auto* tiles_row = new QHBoxLayout;
  tiles_row->addWidget(tiles_, 1);
  tiles_row->addWidget(browse);

  mission_end_ = new QComboBox(this);
  mission_end_->setObjectName("exportMissionEnd");
  mission_end_->addItem(tr("Return to launch"), false);
  mission_end_->addItem(tr("Land at home"), true);
  mission_end_->setCurrentIndex(settings.export_land ? 1 : 0);
  mission_end_->setToolTip(tr("Last item of an exported .plan or .waypoints mission"));
  firmware_ = new QComboBox(this);
  firmware_->setObjectName("exportFirmware");
  firmware_->addItem(tr("ArduPilot"), static_cast<int>(Firmware::ArduPilot));
  firmware_->addItem(tr("PX4"), static_cast<int>(Firmware::Px4));
  firmware_->setCurrentIndex(std::max(0, firmware_->findData(static_cast<int>(settings.export_firmware))));
  firmware_->setToolTip(tr("Autopilot named in an exported QGroundControl .plan"));

  auto* form = new QFormLayout;
  form->addRow(tr("Default planner"), planner_);
  form->addRow(tr("Curve sample interval"), dt_);
  form->addRow(tr("Display units"), units_);
  form->addRow(tr("Autosave every"), autosave_);
  form->addRow(tr("Offline map tiles"), tiles_row);
  form->addRow(tr("Exported missions end with"), mission_end_);
  form->addRow(tr("Autopilot"), firmware_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);
}

StationSettings SettingsDialog::settings() const {
  StationSettings s = initial_;
  s.default_planner = planner_->currentData().toString();
  s.curve_dt_s = dt_->value();
  s.units = gui::DisplayUnits::fromKey(units_->currentData().toString());
  s.autosave_interval_s = autosave_->value();
  s.tile_directory = tiles_->text().trimmed();
  s.export_land = mission_end_->currentData().toBool();
  s.export_firmware = static_cast<Firmware>(firmware_->currentData().toInt());
  return s;
}

}  // namespace pdm::station
