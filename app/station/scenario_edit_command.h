// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// An undoable replacement of the whole scenario by an edited copy: the edits of the Vehicle and Battery pages
// (a vehicle parameter, a new vehicle, the pack's battery_health) and of the map's fence tool (the geofence,
// the rally points). Holds the scenario before and after and what the change touches, for the document's
// listeners; one change per redo and undo. GUI thread only.
#include <QString>
#include <QUndoCommand>

#include "document.h"

namespace pdm::station {

class ScenarioEditCommand : public QUndoCommand {
 public:
  ScenarioEditCommand(Document* doc, Scenario after, const QString& text,
                      Document::Change change = Document::Change::All, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  [[nodiscard]] bool changes() const { return !(before_ == after_); }
  [[nodiscard]] const Scenario& after() const { return after_; }

 private:
  Document* doc_;
  Scenario before_, after_;
  Document::Change change_;
};

}  // namespace pdm::station
