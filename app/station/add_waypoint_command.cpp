// SPDX-License-Identifier: GPL-3.0-or-later
#include "add_waypoint_command.h"

#include <QCoreApplication>

#include "scenario_edits.h"

namespace pdm::station {

AddWaypointCommand::AddWaypointCommand(Document* doc, const Waypoint& waypoint, QUndoCommand* parent)
    : QUndoCommand(parent),
      doc_(doc),
      before_(doc->scenario()),
      after_(withWaypoint(doc->scenario(), waypoint)) {
  setText(QCoreApplication::translate("AddWaypointCommand", "Add waypoint %1").arg(waypoint.id));
}

void AddWaypointCommand::redo() {
  doc_->setScenario(after_, Document::Change::Waypoints);
}
void AddWaypointCommand::undo() {
  doc_->setScenario(before_, Document::Change::Waypoints);
}

}  // namespace pdm::station
