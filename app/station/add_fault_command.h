// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable addition of a motor fault at the end of the fault list. Acts on the Document it was made for.
// GUI thread only.
#include <QUndoCommand>

#include "document.h"

namespace pdm::station {

class AddFaultCommand : public QUndoCommand {
 public:
  AddFaultCommand(Document* doc, const MotorFault& fault, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  MotorFault fault_;
  std::size_t index_;
};

}  // namespace pdm::station
