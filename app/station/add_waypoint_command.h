// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable addition of a waypoint, which also joins the initial route just before the final return home.
// Holds the scenario before and after, computed once; acts on the Document it was made for, one change
// per redo and undo. GUI thread only.
#include <QUndoCommand>

#include "document.h"

namespace pdm::station {

class AddWaypointCommand : public QUndoCommand {
 public:
  AddWaypointCommand(Document* doc, const Waypoint& waypoint, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  // The scenario as this edit leaves it (for checking the edit before pushing it).
  [[nodiscard]] const Scenario& after() const { return after_; }

 private:
  Document* doc_;
  Scenario before_, after_;
};

}  // namespace pdm::station
