// SPDX-License-Identifier: GPL-3.0-or-later
#include "add_waypoint_command.h"

#include <QCoreApplication>

#include "scenario_edits.h"

namespace pdm::station {

AddWaypointCommand::AddWaypointCommand(Document* doc, const Waypoint& waypoint, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), waypoint_(waypoint), route_before_(doc->scenario().initial_route) {
  setText(QCoreApplication::translate("AddWaypointCommand", "Add waypoint %1").arg(waypoint.id));
}

void AddWaypointCommand::redo() {
  doc_->insertWaypoint(doc_->scenario().waypoints.size(), waypoint_);
  doc_->setInitialRoute(routeWithWaypoint(route_before_, waypoint_.id));
}

void AddWaypointCommand::undo() {
  doc_->setInitialRoute(route_before_);
  doc_->removeWaypoint(waypoint_.id);
}

}  // namespace pdm::station
