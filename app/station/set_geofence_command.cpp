// SPDX-License-Identifier: GPL-3.0-or-later
#include "set_geofence_command.h"

namespace pdm::station {

SetGeofenceCommand::SetGeofenceCommand(Document* doc, const Geofence& fence, const QString& text,
                                       QUndoCommand* parent)
    : QUndoCommand(text, parent), doc_(doc), before_(doc->scenario()), after_(doc->scenario()) {
  if (fence.empty() && fence.margin_m == 0.0)
    after_.geofence.reset();
  else
    after_.geofence = fence;
}

// The fence changes what every route can fly: the views and the baseline refresh as for a waypoint edit.
void SetGeofenceCommand::redo() {
  doc_->setScenario(after_, Document::Change::Waypoints);
}

void SetGeofenceCommand::undo() {
  doc_->setScenario(before_, Document::Change::Waypoints);
}

}  // namespace pdm::station
