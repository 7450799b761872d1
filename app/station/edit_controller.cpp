// SPDX-License-Identifier: GPL-3.0-or-later
#include "edit_controller.h"

#include <memory>

#include "add_fault_command.h"
#include "add_waypoint_command.h"
#include "edit_fault_command.h"
#include "edit_waypoint_field_command.h"
#include "move_waypoint_command.h"
#include "set_uncertainty_command.h"
#include "remove_fault_command.h"
#include "remove_waypoint_command.h"
#include "scenario_edits.h"
#include "scenario_validation.h"

namespace pdm::station {

EditController::EditController(Document* doc, QObject* parent) : QObject(parent), doc_(doc) {}

void EditController::moveWaypoint(int id, double x_m, double y_m) {
  if (id == 1) {
    emit rejected(tr("Home (waypoint 1) is the origin of the local frame and cannot be moved"));
    return;
  }
  Scenario next = doc_->scenario();
  for (Waypoint& w : next.waypoints)
    if (w.id == id) {
      w.x_m = x_m;
      w.y_m = y_m;
    }
  pushChecked(new MoveWaypointCommand(doc_, id, x_m, y_m), next);
}

void EditController::editWaypointField(int id, gui::WaypointField field, const QVariant& si_value) {
  auto command = std::make_unique<EditWaypointFieldCommand>(doc_, id, field, si_value);
  Scenario next = doc_->scenario();
  for (Waypoint& w : next.waypoints)
    if (w.id == id) w = command->after();
  pushChecked(command.release(), next);
}

void EditController::addWaypoint(double x_m, double y_m) {
  auto command = std::make_unique<AddWaypointCommand>(doc_, newWaypointAt(doc_->scenario(), x_m, y_m));
  const Scenario& next = command->after();
  pushChecked(command.release(), next);
}

void EditController::removeWaypoint(int id) {
  if (id == 1) {
    emit rejected(tr("Home (waypoint 1) cannot be removed"));
    return;
  }
  if (!doc_->scenario().findWaypoint(id)) return;
  auto command = std::make_unique<RemoveWaypointCommand>(doc_, id);
  const Scenario& next = command->after();
  pushChecked(command.release(), next);
}

void EditController::addFault(const MotorFault& fault) {
  Scenario next = doc_->scenario();
  next.faults.push_back(fault);
  pushFaultEdit(new AddFaultCommand(doc_, fault), next, -1);
}

void EditController::editFault(int index, const MotorFault& fault) {
  if (index < 0 || index >= static_cast<int>(doc_->scenario().faults.size())) return;
  Scenario next = doc_->scenario();
  next.faults[static_cast<std::size_t>(index)] = fault;
  if (next.faults == doc_->scenario().faults) return;
  pushFaultEdit(new EditFaultCommand(doc_, static_cast<std::size_t>(index), fault), next, index);
}

void EditController::removeFault(int index) {
  if (index < 0 || index >= static_cast<int>(doc_->scenario().faults.size())) return;
  Scenario next = doc_->scenario();
  next.faults.erase(next.faults.begin() + index);
  pushFaultEdit(new RemoveFaultCommand(doc_, static_cast<std::size_t>(index)), next, index);
}

void EditController::setUncertaintyPreset(UncertaintyPreset preset) {
  auto* command = new SetUncertaintyCommand(doc_, preset);
  if (!command->changes()) {
    delete command;
    return;
  }
  pushChecked(command, withUncertaintyPreset(doc_->scenario(), preset));
}

void EditController::pushFaultEdit(QUndoCommand* command, const Scenario& result, int index) {
  QString problems;
  if (!pushChecked(command, result, &problems)) emit faultEditRejected(index, problems);
}

bool EditController::pushChecked(QUndoCommand* command, const Scenario& result, QString* problems) {
  std::unique_ptr<QUndoCommand> owned(command);
  const std::vector<LoadIssue> issues = validateScenario(result);
  if (!issues.empty()) {
    QStringList lines;
    for (const LoadIssue& i : issues) lines << QString::fromStdString(i.toString());
    if (problems) *problems = lines.join(QStringLiteral("; "));
    emit rejected(tr("%1 was not applied: %2").arg(owned->text(), lines.join(QStringLiteral("; "))));
    return false;
  }
  const QString text = owned->text();
  doc_->undoStack()->push(owned.release());
  emit applied(text);
  return true;
}

}  // namespace pdm::station
