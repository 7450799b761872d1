// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable change of the fault at an index of the fault list. Holds the fault before and after; acts on
// the Document it was made for. GUI thread only.
#include <QUndoCommand>

#include "document.h"

namespace pdm::station {

class EditFaultCommand : public QUndoCommand {
 public:
  EditFaultCommand(Document* doc, std::size_t index, const MotorFault& fault, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  std::size_t index_;
  MotorFault before_, after_;
};

}  // namespace pdm::station
