// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable choice of an uncertainty preset (uncertainty/uncertainty_preset.h): replaces the scenario's
// `simulation.mode`, `environment.wind` and `uncertainty` blocks, keeping everything else. Holds the
// scenario before and after; one change per redo and undo. GUI thread only.
#include <QUndoCommand>

#include "document.h"
#include "uncertainty/uncertainty_preset.h"

namespace pdm::station {

class SetUncertaintyCommand : public QUndoCommand {
 public:
  SetUncertaintyCommand(Document* doc, UncertaintyPreset preset, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  // Whether the preset changes anything (an unchanged one need not be pushed).
  [[nodiscard]] bool changes() const { return !(before_ == after_); }

 private:
  Document* doc_;
  Scenario before_, after_;
};

}  // namespace pdm::station
