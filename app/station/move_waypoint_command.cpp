// SPDX-License-Identifier: GPL-3.0-or-later
#include "move_waypoint_command.h"

#include <QCoreApplication>

namespace pdm::station {

MoveWaypointCommand::MoveWaypointCommand(Document* doc, int id, double x_m, double y_m, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), id_(id), new_x_m_(x_m), new_y_m_(y_m) {
  if (const Waypoint* w = doc_->scenario().findWaypoint(id)) {
    old_x_m_ = w->x_m;
    old_y_m_ = w->y_m;
  }
  setText(QCoreApplication::translate("MoveWaypointCommand", "Move waypoint %1").arg(id));
}

void MoveWaypointCommand::redo() {
  moveTo(new_x_m_, new_y_m_);
}
void MoveWaypointCommand::undo() {
  moveTo(old_x_m_, old_y_m_);
}

void MoveWaypointCommand::moveTo(double x_m, double y_m) {
  const Waypoint* w = doc_->scenario().findWaypoint(id_);
  if (!w) return;
  Waypoint moved = *w;
  moved.x_m = x_m;
  moved.y_m = y_m;
  doc_->setWaypoint(moved);
}

}  // namespace pdm::station
