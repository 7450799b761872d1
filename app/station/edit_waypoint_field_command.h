// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable change of one field of one waypoint (a table edit), the value in SI units. Holds the waypoint
// before and after; acts on the Document it was made for, which must outlive it. GUI thread only.
#include <QUndoCommand>
#include <QVariant>

#include "document.h"
#include "waypoint_field.h"

namespace pdm::station {

class EditWaypointFieldCommand : public QUndoCommand {
 public:
  EditWaypointFieldCommand(Document* doc, int id, gui::WaypointField field, const QVariant& value,
                           QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  // The waypoint as this edit leaves it (for checking the edit before pushing it).
  [[nodiscard]] const Waypoint& after() const { return after_; }

 private:
  Document* doc_;
  Waypoint before_, after_;
};

}  // namespace pdm::station
