// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable removal of a waypoint: it also leaves the initial route, and a fault onset on a leg through it
// moves to the leg that replaces it (scenario_edits.h). Holds the scenario before and after, computed once;
// acts on the Document it was made for, one change per redo and undo. GUI thread only.
#include <QUndoCommand>

#include "document.h"

namespace pdm::station {

class RemoveWaypointCommand : public QUndoCommand {
 public:
  RemoveWaypointCommand(Document* doc, int id, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  // The scenario as this edit leaves it (for checking the edit before pushing it).
  [[nodiscard]] const Scenario& after() const { return after_; }

 private:
  Document* doc_;
  Scenario before_, after_;
};

}  // namespace pdm::station
