// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable removal of a waypoint: it also leaves the initial route, and a fault onset on a leg through it
// moves to the leg that replaces it (scenario_edits.h). Holds waypoints, route and faults before and after;
// acts on the Document it was made for. GUI thread only.
#include <QUndoCommand>

#include "document.h"

namespace pdm::station {

class RemoveWaypointCommand : public QUndoCommand {
 public:
  RemoveWaypointCommand(Document* doc, int id, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  void apply(const Scenario& s);
  Document* doc_;
  Scenario before_, after_;  // only waypoints, route and faults are applied
};

}  // namespace pdm::station
