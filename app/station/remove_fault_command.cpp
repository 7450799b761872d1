// SPDX-License-Identifier: GPL-3.0-or-later
#include "remove_fault_command.h"

#include <QCoreApplication>

namespace pdm::station {

RemoveFaultCommand::RemoveFaultCommand(Document* doc, std::size_t index, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), index_(index) {
  if (index < doc->scenario().faults.size()) fault_ = doc->scenario().faults[index];
  setText(QCoreApplication::translate("RemoveFaultCommand", "Remove fault %1").arg(index + 1));
}

void RemoveFaultCommand::redo() {
  doc_->removeFault(index_);
}
void RemoveFaultCommand::undo() {
  doc_->insertFault(index_, fault_);
}

}  // namespace pdm::station
