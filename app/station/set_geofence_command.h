// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Undoable replacement of the scenario's geofence (docs/station.md, "Geofences and rally points"): the map's
// fence tool sends the whole new fence after each gesture (a vertex moved, a circle added, a zone toggled
// between inclusion and exclusion); a fence without a zone and without a margin becomes no `geofence` at
// all. Holds the scenario before and after; one change per redo and undo. GUI thread only.
#include <QUndoCommand>

#include "document.h"

namespace pdm::station {

class SetGeofenceCommand : public QUndoCommand {
 public:
  SetGeofenceCommand(Document* doc, const Geofence& fence, const QString& text,
                     QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  [[nodiscard]] const Scenario& after() const { return after_; }
  [[nodiscard]] bool changes() const { return !(before_ == after_); }

 private:
  Document* doc_;
  Scenario before_, after_;
};

}  // namespace pdm::station
