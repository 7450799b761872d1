// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario_edit_command.h"

namespace pdm::station {

ScenarioEditCommand::ScenarioEditCommand(Document* doc, Scenario after, const QString& text,
                                         Document::Change change, QUndoCommand* parent)
    : QUndoCommand(text, parent),
      doc_(doc),
      before_(doc->scenario()),
      after_(std::move(after)),
      change_(change) {}

void ScenarioEditCommand::redo() {
  doc_->setScenario(after_, change_);
}

void ScenarioEditCommand::undo() {
  doc_->setScenario(before_, change_);
}

}  // namespace pdm::station
