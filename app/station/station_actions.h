// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Every menu and toolbar action of the main window, created with its text, icon, shortcut and tooltip and
// not yet connected (the main window wires them). The actions are children of `owner`. GUI thread only.
#include <QAction>

class QUndoStack;

namespace pdm::station {

struct StationActions {
  StationActions(QObject* owner, QUndoStack* undo_stack);

  QAction* new_file;
  QAction* open;
  QAction* save;
  QAction* save_as;
  QAction* import_mission;
  QAction* export_route;
  QAction* quit;
  QAction* undo;
  QAction* redo;
  QAction* add_waypoint;
  QAction* remove_waypoint;
  QAction* settings;
  QAction* fit_map;
  QAction* zoom_in;
  QAction* zoom_out;
  QAction* show_tracks;  // checkable
  QAction* show_map;
  QAction* show_curves;
  QAction* show_fly;
  QAction* run;
  QAction* cancel;
  QAction* about;
};

}  // namespace pdm::station
