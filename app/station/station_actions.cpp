// SPDX-License-Identifier: GPL-3.0-or-later
#include "station_actions.h"

#include <QApplication>
#include <QIcon>
#include <QStyle>
#include <QUndoStack>

namespace pdm::station {
namespace {

QAction* make(QObject* owner, const QString& text, const QKeySequence& key, const QString& tip,
              const QIcon& icon = {}) {
  auto* a = new QAction(icon, text, owner);
  if (!key.isEmpty()) a->setShortcut(key);
  const QString shortcut =
      key.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(key.toString(QKeySequence::NativeText));
  a->setToolTip(tip + shortcut);
  a->setStatusTip(tip);
  return a;
}

// The platform's key for `key`, or `fallback` where it has none: a plain X11 session (no desktop's theme)
// binds neither Save As nor Preferences.
QKeySequence standardOr(QKeySequence::StandardKey key, const QKeySequence& fallback) {
  const QKeySequence platform(key);
  return platform.isEmpty() ? fallback : platform;
}

QIcon standard(QStyle::StandardPixmap p) {
  return QApplication::style()->standardIcon(p);
}

}  // namespace

StationActions::StationActions(QObject* owner, QUndoStack* undo_stack) {
  new_file = make(owner, QObject::tr("&New"), QKeySequence::New, QObject::tr("Start a new mission"),
                  standard(QStyle::SP_FileIcon));
  open = make(owner, QObject::tr("&Open..."), QKeySequence::Open, QObject::tr("Open a scenario file"),
              standard(QStyle::SP_DialogOpenButton));
  save = make(owner, QObject::tr("&Save"), QKeySequence::Save, QObject::tr("Save the mission"),
              standard(QStyle::SP_DialogSaveButton));
  save_as = make(owner, QObject::tr("Save &As..."),
                 standardOr(QKeySequence::SaveAs, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)),
                 QObject::tr("Save the mission under a new name"));
  import_mission = make(owner, QObject::tr("&Import Mission..."), QKeySequence(Qt::CTRL | Qt::Key_I),
                        QObject::tr("Make a new mission from a QGroundControl .plan or Mission Planner "
                                    ".waypoints file"));
  export_route = make(owner, QObject::tr("&Export Route..."), QKeySequence(Qt::CTRL | Qt::Key_E),
                      QObject::tr("Write the chosen candidate route for a ground station: .plan, .waypoints, "
                                  ".kml, .geojson or .csv with the predictions"));
  // Enabled once a plan has a chosen route (the main window follows the export controller).
  export_route->setEnabled(false);
  quit = make(owner, QObject::tr("&Quit"), standardOr(QKeySequence::Quit, QKeySequence(Qt::CTRL | Qt::Key_Q)),
              QObject::tr("Leave PDM Station"));
  quit->setMenuRole(QAction::QuitRole);

  undo = undo_stack->createUndoAction(owner, QObject::tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setIcon(standard(QStyle::SP_ArrowBack));
  redo = undo_stack->createRedoAction(owner, QObject::tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  redo->setIcon(standard(QStyle::SP_ArrowForward));
  add_waypoint = make(owner, QObject::tr("&Add Waypoint"), QKeySequence(Qt::CTRL | Qt::Key_Insert),
                      QObject::tr("Add a waypoint at the centre of the map (or double-click the map)"),
                      QIcon(":/icons/waypoint-add.svg"));
  remove_waypoint = make(owner, QObject::tr("&Remove Waypoint"), QKeySequence(Qt::CTRL | Qt::Key_Delete),
                         QObject::tr("Remove the selected waypoint (or press Delete on the map)"));
  settings = make(owner, QObject::tr("Se&ttings..."),
                  standardOr(QKeySequence::Preferences, QKeySequence(Qt::CTRL | Qt::Key_Comma)),
                  QObject::tr("Default planner, curve sample interval, units, autosave"));
  settings->setMenuRole(QAction::PreferencesRole);

  fit_map = make(owner, QObject::tr("&Fit to Mission"), QKeySequence(Qt::CTRL | Qt::Key_0),
                 QObject::tr("Show every waypoint on the map"), QIcon(":/icons/fit.svg"));
  zoom_in = make(owner, QObject::tr("Zoom &In"), QKeySequence::ZoomIn, QObject::tr("Zoom the map in"));
  zoom_out = make(owner, QObject::tr("Zoom &Out"), QKeySequence::ZoomOut, QObject::tr("Zoom the map out"));
  show_tracks =
      make(owner, QObject::tr("Predicted &Tracks"), QKeySequence(Qt::CTRL | Qt::Key_T),
           QObject::tr("Draw the simulated ground tracks of the selected routes, with the straight legs "
                       "as faint guides"));
  show_tracks->setCheckable(true);
  show_tracks->setChecked(true);
  show_map =
      make(owner, QObject::tr("&Map"), QKeySequence(Qt::CTRL | Qt::Key_1), QObject::tr("Show the map"));
  show_curves = make(owner, QObject::tr("&Curves"), QKeySequence(Qt::CTRL | Qt::Key_2),
                     QObject::tr("Show the predicted battery, temperature and index curves"));
  show_fly = make(owner, QObject::tr("&Fly"), QKeySequence(Qt::CTRL | Qt::Key_3),
                  QObject::tr("Rehearse the mission in the Fly mode: fly, then replay the flight"));

  run = make(owner, QObject::tr("&Run Planner"), QKeySequence(Qt::CTRL | Qt::Key_R),
             QObject::tr("Replan from the fault with the chosen planner"), QIcon(":/icons/run.svg"));
  cancel = make(owner, QObject::tr("&Cancel Planner"), QKeySequence(Qt::Key_Escape),
                QObject::tr("Stop the planner and keep the best route so far"), QIcon(":/icons/cancel.svg"));
  cancel->setEnabled(false);
  about = make(owner, QObject::tr("&About PDM Station"), QKeySequence::HelpContents,
               QObject::tr("Version and library information"));
  about->setMenuRole(QAction::AboutRole);
}

}  // namespace pdm::station
