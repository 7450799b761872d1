// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Turns the widgets' edit intents into undo commands on the Document. Each edit is first checked on a copy
// of the scenario against the loader's rules (scenario_validation.h): a valid one is pushed (applied()),
// an invalid one leaves the document unchanged and reports why (rejected()). GUI thread only; does not own
// the document.
#include <QObject>
#include <QString>
#include <QVariant>

#include "core_metatypes.h"
#include "document.h"
#include "uncertainty/uncertainty_preset.h"
#include "waypoint_field.h"

class QUndoCommand;

namespace pdm::station {

class EditController : public QObject {
  Q_OBJECT

 public:
  explicit EditController(Document* doc, QObject* parent = nullptr);

 public slots:
  void moveWaypoint(int id, double x_m, double y_m);
  void editWaypointField(int id, pdm::gui::WaypointField field, const QVariant& si_value);
  void addWaypoint(double x_m, double y_m);
  void removeWaypoint(int id);
  void addFault(const pdm::MotorFault& fault);
  void editFault(int index, const pdm::MotorFault& fault);
  void removeFault(int index);
  void setUncertaintyPreset(pdm::UncertaintyPreset preset);

 signals:
  void applied(const QString& description);
  void rejected(const QString& message);
  // A fault edit was refused (besides rejected()): `index` the fault, -1 for one being added; `problems` the
  // loader's messages, without the command's name.
  void faultEditRejected(int index, const QString& problems);

 private:
  // Pushes `command` when `result` passes the checks; deletes it otherwise. Returns whether it was pushed.
  bool pushChecked(QUndoCommand* command, const Scenario& result, QString* problems = nullptr);
  void pushFaultEdit(QUndoCommand* command, const Scenario& result, int index);

  Document* doc_;
};

}  // namespace pdm::station
