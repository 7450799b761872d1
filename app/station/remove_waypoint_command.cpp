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
  apply(after_);
}
void RemoveWaypointCommand::undo() {
  apply(before_);
}

void RemoveWaypointCommand::apply(const Scenario& s) {
  doc_->setFaults(s.faults);
  doc_->setInitialRoute(s.initial_route);
  doc_->setWaypoints(s.waypoints);
}

}  // namespace pdm::station
