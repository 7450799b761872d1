// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable addition of a waypoint, which also joins the initial route just before the final return home.
// Holds the waypoint and the route before; acts on the Document it was made for. GUI thread only.
#include <QUndoCommand>
#include <vector>

#include "document.h"

namespace pdm::station {

class AddWaypointCommand : public QUndoCommand {
 public:
  AddWaypointCommand(Document* doc, const Waypoint& waypoint, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  Waypoint waypoint_;
  std::vector<int> route_before_;
};

}  // namespace pdm::station
