// SPDX-License-Identifier: GPL-3.0-or-later
#include "add_fault_command.h"

#include <QCoreApplication>

namespace pdm::station {

AddFaultCommand::AddFaultCommand(Document* doc, const MotorFault& fault, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), fault_(fault), index_(doc->scenario().faults.size()) {
  setText(QCoreApplication::translate("AddFaultCommand", "Add a fault of motor %1").arg(fault.motor));
}

void AddFaultCommand::redo() {
  doc_->insertFault(index_, fault_);
}
void AddFaultCommand::undo() {
  doc_->removeFault(index_);
}

}  // namespace pdm::station
