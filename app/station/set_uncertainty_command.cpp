// SPDX-License-Identifier: GPL-3.0-or-later
#include "set_uncertainty_command.h"

#include <QCoreApplication>

namespace pdm::station {

SetUncertaintyCommand::SetUncertaintyCommand(Document* doc, UncertaintyPreset preset, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), before_(doc->scenario()), after_(withUncertaintyPreset(before_, preset)) {
  setText(QCoreApplication::translate("SetUncertaintyCommand", "Uncertainty: %1")
              .arg(QString::fromUtf8(uncertaintyPresetName(preset).data())));
}

void SetUncertaintyCommand::redo() {
  doc_->setScenario(after_, Document::Change::Uncertainty);
}

void SetUncertaintyCommand::undo() {
  doc_->setScenario(before_, Document::Change::Uncertainty);
}

}  // namespace pdm::station
