// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// An undoable replacement of the whole scenario by an edited copy, for the edits of the Vehicle and Battery
// pages (a vehicle parameter, a new vehicle, the pack's battery_health): holds the scenario before and after;
// one change per redo and undo. GUI thread only.
#include <QString>
#include <QUndoCommand>

#include "document.h"

namespace pdm::station {

class ScenarioEditCommand : public QUndoCommand {
 public:
  ScenarioEditCommand(Document* doc, Scenario after, const QString& text, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  [[nodiscard]] bool changes() const { return !(before_ == after_); }

 private:
  Document* doc_;
  Scenario before_, after_;
};

}  // namespace pdm::station
