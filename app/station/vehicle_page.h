// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Vehicle tab: the mission's vehicle as its pdm-vehicle file holds it, one row per entry with value,
// unit and source. Editing a value or a source checks it against the file's range and the whole scenario
// against the loader's rules (a vehicle whose stall speed passes a waypoint's airspeed is refused), then
// pushes one undo step on the document; the planner plans with what is shown. Buttons: a new vehicle from
// the bundled edge540, open a vehicle file, save the vehicle as a pdm-vehicle file, fly a fitted cell file.
// An edited vehicle is kept inline in the scenario until it is saved. GUI thread only; borrows the document.
#include <QString>
#include <QWidget>

#include "document.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace pdm::station {

class VehiclePage : public QWidget {
  Q_OBJECT

 public:
  enum Column { kName = 0, kValue = 1, kUnit = 2, kSource = 3 };

  explicit VehiclePage(Document* doc, QWidget* parent = nullptr);

  void setInteractive(bool interactive) { interactive_ = interactive; }
  [[nodiscard]] QTableWidget* table() const { return table_; }
  // The row of a file key ("mass_kg", "battery_cell/Rs"); -1 when not shown.
  [[nodiscard]] int rowOf(const QString& key) const;

 public slots:
  bool newFromBundled(const QString& name = QStringLiteral("edge540"));
  bool openVehicleFile(const QString& path = {});  // empty: asks
  bool saveVehicleFile(const QString& path = {});  // empty: asks
  bool useCellFile(const QString& path = {});      // empty: asks; the vehicle's battery_cell names it
  // One edit as the table makes it; false (and the reason in message()) when refused.
  bool editValue(const QString& key, const QString& text);
  bool editSource(const QString& key, const QString& text);

 signals:
  void message(const QString& text);

 private:
  void refresh();
  void onCellChanged(int row, int column);
  bool pushVehicle(const VehicleParams& vehicle, const QString& what, const std::string& vehicle_ref = {});

  Document* doc_;
  QLabel* summary_;
  QTableWidget* table_;
  bool interactive_ = true;
  bool refreshing_ = false;
};

}  // namespace pdm::station
