// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable move of one waypoint to (x, y) in the local frame (a drag on the map). Holds the old and new
// position; acts on the Document it was made for, which must outlive it. GUI thread only.
#include <QUndoCommand>

#include "document.h"

namespace pdm::station {

class MoveWaypointCommand : public QUndoCommand {
 public:
  MoveWaypointCommand(Document* doc, int id, double x_m, double y_m, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  void moveTo(double x_m, double y_m);
  Document* doc_;
  int id_;
  double old_x_m_ = 0.0, old_y_m_ = 0.0, new_x_m_, new_y_m_;
};

}  // namespace pdm::station
