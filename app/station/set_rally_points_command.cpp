// SPDX-License-Identifier: GPL-3.0-or-later
#include "set_rally_points_command.h"

namespace pdm::station {

SetRallyPointsCommand::SetRallyPointsCommand(Document* doc, const std::vector<RallyPoint>& rally_points,
                                             const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), doc_(doc), before_(doc->scenario()), after_(doc->scenario()) {
  after_.rally_points = rally_points;
}

void SetRallyPointsCommand::redo() {
  doc_->setScenario(after_, Document::Change::Waypoints);
}

void SetRallyPointsCommand::undo() {
  doc_->setScenario(before_, Document::Change::Waypoints);
}

}  // namespace pdm::station
