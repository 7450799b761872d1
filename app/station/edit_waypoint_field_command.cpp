// SPDX-License-Identifier: GPL-3.0-or-later
#include "edit_waypoint_field_command.h"

#include <QCoreApplication>

namespace pdm::station {

EditWaypointFieldCommand::EditWaypointFieldCommand(Document* doc, int id, gui::WaypointField field,
                                                   const QVariant& value, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc) {
  if (const Waypoint* w = doc_->scenario().findWaypoint(id)) before_ = *w;
  after_ = before_;
  gui::setWaypointField(after_, field, value);
  setText(QCoreApplication::translate("EditWaypointFieldCommand", "Set the %1 of waypoint %2")
              .arg(gui::waypointFieldName(field))
              .arg(id));
}

void EditWaypointFieldCommand::redo() {
  doc_->setWaypoint(after_);
}
void EditWaypointFieldCommand::undo() {
  doc_->setWaypoint(before_);
}

}  // namespace pdm::station
