// SPDX-License-Identifier: GPL-3.0-or-later
#include "remove_waypoint_command.h"

#include <QCoreApplication>

#include "scenario_edits.h"

namespace pdm::station {

RemoveWaypointCommand::RemoveWaypointCommand(Document* doc, int id, QUndoCommand* parent)
    : QUndoCommand(parent),
      doc_(doc),
      before_(doc->scenario()),
      after_(withoutWaypoint(doc->scenario(), id)) {
  setText(QCoreApplication::translate("RemoveWaypointCommand", "Remove waypoint %1").arg(id));
}

void RemoveWaypointCommand::redo() {
  doc_->setScenario(after_, Document::Change::Waypoints);
}
void RemoveWaypointCommand::undo() {
  doc_->setScenario(before_, Document::Change::Waypoints);
}

}  // namespace pdm::station
