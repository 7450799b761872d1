// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario_edit_command.h"

namespace pdm::station {

ScenarioEditCommand::ScenarioEditCommand(Document* doc, Scenario after, const QString& text,
                                         QUndoCommand* parent)
    : QUndoCommand(text, parent), doc_(doc), before_(doc->scenario()), after_(std::move(after)) {}

void ScenarioEditCommand::redo() {
  doc_->setScenario(after_, Document::Change::All);
}

void ScenarioEditCommand::undo() {
  doc_->setScenario(before_, Document::Change::All);
}

}  // namespace pdm::station
