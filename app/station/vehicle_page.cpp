// SPDX-License-Identifier: GPL-3.0-or-later
#include "vehicle_page.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "io/atomic_file_write.h"
#include "io/battery_cell_file.h"
#include "io/bundled_vehicles.h"
#include "io/vehicle_io.h"
#include "scenario_edit_command.h"
#include "scenario_validation.h"
#include "vehicle_edits.h"

namespace pdm::station {
namespace {

constexpr const char* kVehicleFilter = "PDM vehicle (*.json);;All files (*)";

QString text(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace

VehiclePage::VehiclePage(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* layout = new QVBoxLayout(this);
  auto* buttons = new QHBoxLayout;
  auto button = [&](const QString& label, const QString& tip, auto slot) {
    auto* b = new QPushButton(label, this);
    b->setToolTip(tip);
    connect(b, &QPushButton::clicked, this, slot);
    buttons->addWidget(b);
    return b;
  };
  button(tr("New vehicle from edge540"),
         tr("Replace the mission's vehicle with a copy of the bundled Edge 540"),
         [this] { newFromBundled(); });
  button(tr("Open vehicle…"), tr("Fly a pdm-vehicle file"), [this] { openVehicleFile(); });
  button(tr("Save vehicle as…"), tr("Write the vehicle shown as a pdm-vehicle file"),
         [this] { saveVehicleFile(); });
  button(tr("Use cell file…"),
         tr("Build the pack of a fitted cell (pdm battery fit -o CELL.json): the vehicle's battery_cell "
            "names it"),
         [this] { useCellFile(); });
  buttons->addStretch(1);
  layout->addLayout(buttons);
  summary_ = new QLabel(this);
  summary_->setObjectName("vehicleSummary");
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  table_ = new QTableWidget(0, 4, this);
  table_->setObjectName("vehicleTable");
  table_->setHorizontalHeaderLabels({tr("Parameter"), tr("Value"), tr("Unit"), tr("Source")});
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(22);
  table_->horizontalHeader()->setSectionResizeMode(kName, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(kValue, QHeaderView::Interactive);
  table_->horizontalHeader()->setSectionResizeMode(kUnit, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setColumnWidth(kValue, 140);
  table_->setToolTip(tr("Double-click a value or a source to edit it; every change can be undone (Ctrl+Z)"));
  layout->addWidget(table_, 1);
  connect(table_, &QTableWidget::cellChanged, this, &VehiclePage::onCellChanged);
  connect(doc_, &Document::changed, this, [this] { refresh(); });
  refresh();
}

int VehiclePage::rowOf(const QString& key) const {
  for (int r = 0; r < table_->rowCount(); ++r)
    if (table_->item(r, kName)->data(Qt::UserRole).toString() == key) return r;
  return -1;
}

void VehiclePage::refresh() {
  refreshing_ = true;
  const Scenario& s = doc_->scenario();
  const VehicleParams& v = s.vehicle;
  const QString where =
      s.vehicle_ref.empty() ? tr("kept in the mission file") : tr("from %1").arg(text(s.vehicle_ref));
  summary_->setText(
      tr("<b>%1</b> (%2). Pack: %3 x %4 cells of %5, %6 Ah as built%7.")
          .arg(text(v.name), where)
          .arg(v.cells_series)
          .arg(QString::number(v.parallelFactor(), 'g', 4),
               v.fittedCell() ? text(v.battery_cell_file) : tr("the bundled ProgPy cell"),
               QString::number(v.adjustedCell().pack(v.cells_series, v.parallelFactor()).qMax / 3600.0, 'f',
                               2),
               s.battery_health ? tr("; flown at %1 % capacity, resistance x %2 (Battery tab)")
                                      .arg(100.0 * s.battery_health->capacity_fraction, 0, 'f', 1)
                                      .arg(s.battery_health->resistance_factor, 0, 'f', 2)
                                : QString()));
  const std::vector<VehicleRow> rows = vehicleRows(v);
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const VehicleRow& row = rows[static_cast<std::size_t>(r)];
    auto item = [&](const std::string& t, bool editable) {
      auto* i = new QTableWidgetItem(text(t));
      if (!editable) i->setFlags(i->flags() & ~Qt::ItemIsEditable);
      return i;
    };
    auto* name = item(row.key, false);
    name->setData(Qt::UserRole, text(row.key));
    table_->setItem(r, kName, name);
    table_->setItem(r, kValue, item(row.value, row.value_editable));
    table_->setItem(r, kUnit, item(row.unit, false));
    table_->setItem(r, kSource, item(row.source, row.source_editable));
    table_->item(r, kSource)->setToolTip(text(row.source));
    if (row.key == "cells_parallel" && row.value.empty()) {
      // Absent is a value of its own (the pack from pack_charge_c): say so where a blank row looked lost.
      const QString derived =
          tr("optional; empty: pack_charge_c / qMax = %1").arg(v.parallelFactor(), 0, 'g', 5);
      table_->item(r, kValue)->setToolTip(derived);
      if (row.source.empty()) {
        QTableWidgetItem* source = table_->item(r, kSource);
        source->setText(derived);
        source->setFlags(source->flags() & ~Qt::ItemIsEditable);
        source->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
      }
    }
  }
  refreshing_ = false;
}

void VehiclePage::onCellChanged(int row, int column) {
  if (refreshing_ || (column != kValue && column != kSource)) return;
  const QString key = table_->item(row, kName)->data(Qt::UserRole).toString();
  const QString t = table_->item(row, column)->text();
  // A refused edit restores the row; an accepted one refreshes through the document's change.
  if (!(column == kValue ? editValue(key, t) : editSource(key, t))) refresh();
}

bool VehiclePage::pushVehicle(const VehicleParams& vehicle, const QString& what,
                              const std::string& vehicle_ref) {
  Scenario after = doc_->scenario();
  after.vehicle = vehicle;
  after.vehicle_ref = vehicle_ref;
  // Kept inline, the vehicle's cell file is named where it was found: the mission file may live elsewhere.
  if (vehicle_ref.empty() && !after.vehicle.battery_cell_path.empty())
    after.vehicle.battery_cell_file = after.vehicle.battery_cell_path;
  if (after == doc_->scenario()) return true;
  const auto issues = validateScenario(after);
  if (!issues.empty()) {
    emit message(tr("Not applied: %1").arg(text(issues.front().toString())));
    return false;
  }
  doc_->undoStack()->push(new ScenarioEditCommand(doc_, after, what));
  emit message(what);
  return true;
}

bool VehiclePage::editValue(const QString& key, const QString& t) {
  VehicleParams v = doc_->scenario().vehicle;
  if (auto error = setVehicleValue(v, key.toStdString(), t.trimmed().toStdString())) {
    emit message(tr("Not applied: %1").arg(text(*error)));
    return false;
  }
  return pushVehicle(v, tr("Vehicle: %1 = %2").arg(key, t.trimmed()));
}

bool VehiclePage::editSource(const QString& key, const QString& t) {
  VehicleParams v = doc_->scenario().vehicle;
  setVehicleSource(v, key.toStdString(), t.toStdString());
  return pushVehicle(v, tr("Vehicle: source of %1").arg(key));
}

bool VehiclePage::newFromBundled(const QString& name) {
  const auto v = bundledVehicle(name.toStdString());
  if (!v) {
    emit message(tr("No bundled vehicle %1").arg(name));
    return false;
  }
  return pushVehicle(*v, tr("New vehicle from %1").arg(name), name.toStdString());
}

bool VehiclePage::openVehicleFile(const QString& given) {
  QString path = given;
  if (path.isEmpty() && interactive_)
    path = QFileDialog::getOpenFileName(this, tr("Open vehicle"), {}, tr(kVehicleFilter));
  if (path.isEmpty()) return false;
  const VehicleLoadResult r = loadVehicleFile(path.toStdString());
  if (!r.ok()) {
    emit message(tr("%1: %2").arg(path, r.issues.empty() ? QString() : text(r.issues.front().toString())));
    return false;
  }
  return pushVehicle(*r.vehicle, tr("Vehicle from %1").arg(path), path.toStdString());
}

bool VehiclePage::saveVehicleFile(const QString& given) {
  QString path = given;
  if (path.isEmpty() && interactive_)
    path = QFileDialog::getSaveFileName(this, tr("Save vehicle as"), {}, tr(kVehicleFilter));
  if (path.isEmpty()) return false;
  if (auto failure = writeFileAtomically(writeVehicleText(doc_->scenario().vehicle), path.toStdString())) {
    emit message(tr("Vehicle not saved: %1").arg(text(failure->message)));
    return false;
  }
  emit message(tr("Vehicle saved to %1").arg(path));
  return true;
}

bool VehiclePage::useCellFile(const QString& given) {
  QString path = given;
  if (path.isEmpty() && interactive_)
    path =
        QFileDialog::getOpenFileName(this, tr("Cell file"), {}, tr("Battery cell (*.json);;All files (*)"));
  if (path.isEmpty()) return false;
  const BatteryCellLoad r = loadBatteryCellFile(path.toStdString());
  if (!r.cell) {
    emit message(text(r.error));
    return false;
  }
  VehicleParams v = doc_->scenario().vehicle;
  v.battery_cell_file = QFileInfo(path).absoluteFilePath().toStdString();
  v.battery_cell_path = v.battery_cell_file;
  v.cell = r.cell->params;
  v.cell_initial_soc = r.cell->initial_soc;
  return pushVehicle(v, tr("Vehicle: battery cell %1").arg(path));
}

}  // namespace pdm::station
