// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable removal of the fault at an index of the fault list; undo puts it back at the same index. Acts
// on the Document it was made for. GUI thread only.
#include <QUndoCommand>

#include "document.h"

namespace pdm::station {

class RemoveFaultCommand : public QUndoCommand {
 public:
  RemoveFaultCommand(Document* doc, std::size_t index, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  std::size_t index_;
  MotorFault fault_;
};

}  // namespace pdm::station
