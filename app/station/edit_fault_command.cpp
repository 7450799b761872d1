// SPDX-License-Identifier: GPL-3.0-or-later
#include "edit_fault_command.h"

#include <QCoreApplication>

namespace pdm::station {

EditFaultCommand::EditFaultCommand(Document* doc, std::size_t index, const MotorFault& fault,
                                   QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), index_(index), after_(fault) {
  if (index < doc->scenario().faults.size()) before_ = doc->scenario().faults[index];
  setText(QCoreApplication::translate("EditFaultCommand", "Edit fault %1").arg(index + 1));
}

void EditFaultCommand::redo() {
  doc_->setFault(index_, after_);
}
void EditFaultCommand::undo() {
  doc_->setFault(index_, before_);
}

}  // namespace pdm::station
