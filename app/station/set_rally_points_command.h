// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable replacement of the scenario's rally points (docs/station.md, "Geofences and rally points"): the
// fence tool sends the whole new list after a rally point is added, moved or removed, the rally panel after
// a rename. Holds the scenario before and after; one change per redo and undo. GUI thread only.
#include <QUndoCommand>
#include <vector>

#include "document.h"

namespace pdm::station {

class SetRallyPointsCommand : public QUndoCommand {
 public:
  SetRallyPointsCommand(Document* doc, const std::vector<RallyPoint>& rally_points, const QString& text,
                        QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  [[nodiscard]] const Scenario& after() const { return after_; }
  [[nodiscard]] bool changes() const { return !(before_ == after_); }

 private:
  Document* doc_;
  Scenario before_, after_;
};

}  // namespace pdm::station
